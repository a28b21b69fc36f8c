// pmvs against ViSP 3.5's own closed loop from the same initial poses (docs/stop_rules.md, "The
// ViSP reference"). ViSP: vpImageSimulator + vpMomentCommon / vpFeatureMomentCommon + vpServo (L
// at the desired pose) + vpSimulatorCamera (tests/reference/visp_closed_loop.h). pmvs: the
// moments law with full-turn alpha (ViSP's alpha rule, its threshold scaled) on the free-flying camera, its twist
// saturated as vpSimulatorCamera saturates it (1 m/s, 90 deg/s), rendered by MuJoCo. The scene is the convergence-domain campaign's: 320x240, fovy 45 deg, natural.png
// 0.4 m wide, Z* = 0.8 m, rz* = 10 deg, lambda = 0.5, 25 Hz (ViSP's 40 ms sampling). The poses
// are six of the moments law's failures on the gantry in the first campaign
// (docs/convergence_domain/before/results.csv), one per failure class there, and one easy pose. Both must succeed (< 1 mm, < 0.1 deg), and
// reach |s - s*| < 1e-3 within 15 % of each other's iteration count (measured: 0-13 %; the
// renderers differ: ViSP samples the texture bilinearly without anti-aliasing, MuJoCo mipmaps and
// lights it, so the trajectories part slowly).
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "run_support.h"
#include "visp_closed_loop.h"

namespace pmvs {
namespace {

struct RefPose {
  const char* name;  // its run id in the first campaign (docs/convergence_domain/before/) and verdict
  Eigen::Vector3d dT, dR;
};

void PrintTo(const RefPose& p, std::ostream* os) { *os << p.name; }

// First iteration whose logged |e| is below 1e-3 (-1: never).
int FirstBelow(const std::string& log, double threshold) {
  std::ifstream in(log);
  std::string line;
  std::getline(in, line);
  int col = 0;
  {
    std::stringstream ss(line);
    int i = 0;
    for (std::string c; std::getline(ss, c, ','); ++i)
      if (c == "error_norm") col = i;
  }
  for (int it = 0; std::getline(in, line); ++it) {
    std::stringstream ss(line);
    std::string c;
    for (int i = 0; i <= col; ++i) std::getline(ss, c, ',');
    if (std::atof(c.c_str()) < threshold) return it;
  }
  return -1;
}

class VispReference : public ::testing::TestWithParam<RefPose> {};

TEST_P(VispReference, PmvsFreeCameraMatchesViSPsVerdictAndSpeed) {
  const RefPose& p = GetParam();
  reference::VispLoopOptions o;
  o.texture = test::SourcePath("textures/natural.png");
  o.max_iterations = 1000;  // |e| < 1e-3 comes near 300-400; ViSP's floor is ~1e-5
  const reference::VispLoopResult v = reference::RunVispMomentServo(o, p.dT, p.dR);

  auto vec = [](const Eigen::Vector3d& x) {
    char b[96];
    std::snprintf(b, sizeof b, "[%.6f,%.6f,%.6f]", x(0), x(1), x(2));
    return std::string(b);
  };
  const Scenario s = LoadDefaultScenario(
      {"texture=textures/natural.png", "camera.width=320", "camera.height=240",
       "camera.rate_hz=25", "robot.model=free_camera", "robot.max_linear_speed=1",
       "robot.max_angular_speed=1.5707963", "servo.moments.alpha=full_turn",
       "initial.translation_m=" + vec(p.dT), "initial.rotation_deg=" + vec(p.dR)});
  const test::RunOutcome r = test::RunQuiet(s, "visp_ref");
  const int pmvs_1e3 = FirstBelow(r.dir + "/log.csv", 1e-3);
  std::printf("[visp] %-22s ViSP: %d it to |e|<1e-3, final %.3f mm %.4f deg | pmvs free camera: "
              "%s, %d it to |e|<1e-3, final %.3f mm %.4f deg\n",
              p.name, v.iterations_to_1e3, v.final_translation_mm, v.final_rotation_deg,
              r.status.c_str(), pmvs_1e3, r.t_mm.norm(), r.r_deg.norm());
  EXPECT_FALSE(v.target_lost);
  EXPECT_LT(v.final_translation_mm, 1.0);
  EXPECT_LT(v.final_rotation_deg, 0.1);
  EXPECT_TRUE(r.status == "converged" || r.status == "settled") << r.status;
  EXPECT_LT(r.t_mm.norm(), 1.0);
  EXPECT_LT(r.r_deg.norm(), 0.1);
  ASSERT_GT(v.iterations_to_1e3, 0);
  ASSERT_GT(pmvs_1e3, 0);
  EXPECT_NEAR(pmvs_1e3, v.iterations_to_1e3, 0.15 * v.iterations_to_1e3);
}

INSTANTIATE_TEST_SUITE_P(
    Poses, VispReference,
    ::testing::Values(
        RefPose{"easy", {0.02, -0.03, 0.05}, {3, -2, 5}},
        RefPose{"run_428_diverged", {0.034447, 0.051377, 0.075909}, {2.5536, -14.0278, -0.8724}},
        RefPose{"run_900_max_iterations", {0.063323, -0.080967, 0.080257}, {-3.7372, -20.6046, -8.5393}},
        RefPose{"run_1472_joint_limit", {0.159971, 0.08477, 0.034732}, {14.9566, -19.009, 5.9088}},
        RefPose{"run_1724_max_iterations", {0.162166, 0.136798, -0.065527}, {-15.4906, -19.9147, -20.6752}},
        RefPose{"run_1564_joint_limit", {0.050896, 0.122193, 0.111819}, {-13.9805, -13.8395, -23.666}},
        RefPose{"run_1892_joint_limit", {0.08803, 0.097966, 0.171082}, {-29.748, -26.5764, -0.5977}}));

}  // namespace
}  // namespace pmvs
