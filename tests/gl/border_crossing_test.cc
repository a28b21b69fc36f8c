// Weighted moments across the image border (docs/weighted_moments.md):
// scenarios/border_crossing.yaml, shortened (320x240, 300 frames). The target (1.0 m at
// Z* = 0.6 m) fills more than the view, so part of its texture is always outside the image and
// eq. (29)'s constant-border assumption is broken: the unweighted moments law ends far from the
// goal, the weighted one (w = exp(-K r^4), automatic K) arrives.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "run_support.h"

namespace pmvs {
namespace {

struct Outcome {
  std::string status;
  double t_mm = 0, r_deg = 0;
};

Outcome RunLaw(const std::string& law) {
  const Scenario s = LoadScenario(test::SourcePath("scenarios/border_crossing.yaml"),
                                  {"servo.law=" + law, "camera.width=320", "camera.height=240",
                                   "servo.max_iterations=300"});
  const test::RunOutcome r = test::RunQuiet(s, "border_crossing_" + law);
  return {r.status, r.t_mm.norm(), r.r_deg.norm()};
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
