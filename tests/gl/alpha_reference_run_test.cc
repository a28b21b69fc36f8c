// Full-turn alpha on a small target (docs/alpha_full_turn.md, "The threshold"): natural.png on a
// 0.2 m target at Z* = 0.8 m, alpha* = 80 deg (desired.rotation_deg 102), the camera turned by
// +20 deg about its optical axis. The taught image is half the size of the usual 0.4 m target's,
// so its third-order moments are 1/32 of those; judged on ViSP's absolute 1e-6 every one fell
// under it, the reference could pick no branch, alpha kept its half-turn value while its error
// was wrapped modulo 2 pi, and e_alpha read -160 deg: the run ended target_lost 986 mm away.
// Judged on dimensionless moments, the small target picks its branch as the large one does:
// e_alpha is +20 deg and the run converges to the goal.
#include <cmath>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "run_support.h"

namespace pmvs {
namespace {

std::vector<std::string> Sets(double target_m, const std::string& alpha) {
  return {"texture=textures/natural.png", "camera.width=320", "camera.height=240",
          "robot.model=free_camera", "servo.moments.alpha=" + alpha,
          "target.size_m=" + std::to_string(target_m), "desired.rotation_deg=102",
          "initial.translation_m=[0,0,0]", "initial.rotation_deg=[0,0,20]",
          "servo.max_iterations=900", "output.frame_every=0"};
}

// e_alpha of the run's first frame, in degrees, from log.csv.
double FirstAlphaErrorDeg(const std::string& dir) {
  const std::vector<std::string> rows = test::CsvColumn(dir + "/log.csv", "e_alpha");
  EXPECT_FALSE(rows.empty());
  return rows.empty() ? NAN : std::stod(rows[0]) * 180 / M_PI;
}

TEST(AlphaReferenceRun, ASmallTargetTurnedBy20DegreesConverges) {
  for (double size : {0.2, 0.4}) {
    const Scenario s = LoadDefaultScenario(Sets(size, "full_turn"));
    const test::RunOutcome o = test::RunQuiet(s, "alpha_ref_" + std::to_string(size));
    const double e0 = FirstAlphaErrorDeg(o.dir);
    std::printf("[alpha] target %.1f m: first e_alpha %.2f deg, %s, %.3f mm\n", size, e0,
                o.status.c_str(), o.t_mm.norm());
    EXPECT_NEAR(e0, 20, 1.0) << size;
    EXPECT_TRUE(o.status == "converged" || o.status == "settled") << o.status;
    EXPECT_LT(o.t_mm.norm(), 1.0);
    EXPECT_LT(o.r_deg.norm(), 0.1);
  }
}

// ViSP's absolute threshold (full_turn_visp) on the same small target: the reference has no sign,
// so the run falls back to half turn, says so, and still reads the turn as +20 deg.
TEST(AlphaReferenceRun, ViSPsThresholdOnTheSmallTargetFallsBackToHalfTurn) {
  const Scenario s = LoadDefaultScenario(Sets(0.2, "full_turn_visp"));
  const test::RunOutcome o = test::RunQuiet(s, "alpha_ref_visp");
  const nlohmann::json summary = nlohmann::json::parse(test::Slurp(o.dir + "/summary.json"));
  EXPECT_EQ(summary["law_details"]["alpha"]["effective"], "half_turn");
  EXPECT_EQ(summary["law_details"]["alpha"]["mode"], "full_turn_visp");
  ASSERT_EQ(summary["warnings"].size(), 1u);
  EXPECT_NEAR(FirstAlphaErrorDeg(o.dir), 20, 1.0);
  EXPECT_TRUE(summary["success"].get<bool>()) << o.status;
}

}  // namespace
}  // namespace pmvs
