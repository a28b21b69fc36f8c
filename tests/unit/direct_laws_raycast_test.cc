// The direct laws (docs/direct_laws.md) from the paper's 6-DOF simulation pose through the real
// servo loop (RunServo) on the ray-cast plant (robot.model: raycast, no GL):
// scenarios/paper_sim_6dof.yaml's scene and poses (natural.png, 0.4 m, Z* = 0.8 m, turned 10 deg;
// dT = [10, 10, 70] cm, dR = [20, 20, 30] deg; fovy 45 deg, 30 Hz), at 320 x 240 (the MuJoCo runs
// of tests/gl/direct_laws_run_test.cc are at the scenario's 640 x 480), each law at its reference
// tuning: pgm with the extended spread and with the fixed one, dom with each family and the
// paper's mean interaction matrix. Each arrives within 1 mm and 0.1 deg. From there pure luminance
// crosses the target's plane (docs/results.md), so these runs are beyond its domain.
#include <cstdio>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "direct_law_cases.h"
#include "run_support.h"
#include "test_support.h"

namespace pmvs {
namespace {

test::RunOutcome RunFromThePaperPose(const std::vector<std::string>& law_sets,
                                     const std::string& tag) {
  std::vector<std::string> sets = {"robot.model=raycast", "camera.width=320", "camera.height=240",
                                   "output.frame_every=0"};
  sets.insert(sets.end(), law_sets.begin(), law_sets.end());
  return test::RunQuiet(LoadDefaultScenario(sets), tag);
}

class DirectLawsRaycast : public ::testing::TestWithParam<test::DirectLawCase> {};

TEST_P(DirectLawsRaycast, ArrivesFromThePaperPose) {
  const test::RunOutcome o = RunFromThePaperPose(GetParam().sets, GetParam().name);
  const nlohmann::json s = nlohmann::json::parse(test::Slurp(o.dir + "/summary.json"));
  std::printf("[law] %-16s %s (%s) after %d frames: %.4f mm, %.5f deg\n", GetParam().name.c_str(),
              o.status.c_str(), s["stop_rule"].get<std::string>().c_str(), o.iterations,
              o.t_mm.norm(), o.r_deg.norm());
  EXPECT_TRUE(s["success"].get<bool>()) << o.status << ": " << s["message"];
  EXPECT_LT(o.t_mm.norm(), 1.0);
  EXPECT_LT(o.r_deg.norm(), 0.1);
}

INSTANTIATE_TEST_SUITE_P(
    Reference, DirectLawsRaycast,
    ::testing::ValuesIn(test::DirectLawReferenceCases()),
    [](const auto& info) { return std::string(info.param.name); });

// The extended law's spread (logged as its feature, s_lambda_g_px): it starts at
// lambda_g_initial, never rises, never leaves [lambda_g, lambda_g_initial], and ends at lambda_g;
// the spread gain keeps it above lambda_g for the first frames, while the pose error is still
// large (docs/direct_laws.md, "The spread's gain").
TEST(DirectLawsRaycastSpread, TheExtendedSpreadFallsFromItsFirstToItsFinalValue) {
  const test::RunOutcome o = RunFromThePaperPose({"servo.law=pgm"}, "pgm_spread");
  std::vector<double> spread;
  for (const std::string& c : test::CsvColumn(o.dir + "/log.csv", "s_lambda_g_px")) {
    spread.push_back(std::stod(c));
  }
  ASSERT_GT(spread.size(), 20u);
  // 0.05 and 0.01 of the 320-pixel width.
  EXPECT_DOUBLE_EQ(spread.front(), 16.0);
  EXPECT_NEAR(spread.back(), 3.2, 0.032);
  // At the floor the Gauss-Newton step's spread component changes sign at rounding level: a rise
  // of 1e-9 px there is rounding, a rise of 1e-8 px or more would be the spread turning back.
  for (size_t i = 1; i < spread.size(); ++i) {
    EXPECT_LE(spread[i], spread[i - 1] + 1e-8) << "frame " << i;
    EXPECT_GE(spread[i], 3.2 - 1e-9) << "frame " << i;
  }
  // Ten frames in (1/3 s at spread_gain 2: exp(-2/3) = 0.51 of the way left), well above 3.2 px.
  EXPECT_GT(spread[10], 6.4);
  std::printf("[pgm] spread at frames 0, 5, 10, 20, 40: %.2f %.2f %.2f %.2f %.2f px\n", spread[0],
              spread[5], spread[10], spread[20], spread[std::min<size_t>(40, spread.size() - 1)]);
}

}  // namespace
}  // namespace pmvs
