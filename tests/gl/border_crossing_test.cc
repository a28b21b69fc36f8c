// Issue 10: scenarios/border_crossing.yaml, shortened (320x240, 300 frames). The target (1.0 m at
// Z* = 0.6 m) fills more than the view, so part of its texture is always outside the image and
// eq. (29)'s constant-border assumption is broken: the unweighted moments law ends far from the
// goal, the weighted one (w = exp(-K r^4), automatic K) arrives.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "loop/servo_run.h"
#include "scenario/scenario.h"
#include "test_support.h"

namespace pmvs {
namespace {

struct Outcome {
  std::string status;
  double t_mm = 0, r_deg = 0;
  int iterations = 0;
};

Outcome RunLaw(const std::string& law) {
  const Scenario s = LoadScenario(test::SourcePath("scenarios/border_crossing.yaml"),
                                  {"servo.law=" + law, "camera.width=320", "camera.height=240",
                                   "servo.max_iterations=300"});
  RunOptions o;
  o.out_dir = test::ScratchDir("border_crossing");
  o.progress = false;
  o.write_frames = false;
  const RunResult r = RunServo(s, o);
  const auto& e = r.summary["final_pose_error"];
  Outcome out;
  out.status = r.summary["status"];
  Eigen::Vector3d t, a;
  for (int i = 0; i < 3; ++i) {
    t(i) = e["translation_mm"][i];
    a(i) = e["rotation_deg"][i];
  }
  out.t_mm = t.norm();
  out.r_deg = a.norm();
  out.iterations = r.iterations;
  std::printf("  %-17s %-15s |t| = %9.3f mm  |r| = %8.4f deg  %d it\n", law.c_str(),
              out.status.c_str(), out.t_mm, out.r_deg, out.iterations);
  return out;
}

TEST(BorderCrossingTest, WeightedMomentsArriveWhereUnweightedDoNot) {
  const Outcome w = RunLaw("weighted_moments");
  const Outcome u = RunLaw("moments");
  EXPECT_TRUE(w.status == "converged" || w.status == "max_iterations") << w.status;
  EXPECT_LT(w.t_mm, 2.0);
  EXPECT_LT(w.r_deg, 0.2);
  // The unweighted law ends at least 10x farther (it diverges in the full scenario).
  EXPECT_GT(u.t_mm, 10 * w.t_mm + 5.0);
}

}  // namespace
}  // namespace pmvs
