// The direct laws from the paper's 6-DOF simulation pose on the MuJoCo testbed: the default
// scenario (scenarios/paper_sim_6dof.yaml: dT = [10, 10, 70] cm, dR = [20, 20, 30] deg, natural.png,
// 640 x 480) on the free camera (robot.model free_camera), each law at its reference tuning
// (docs/direct_laws.md): pgm with the extended and the fixed spread, dom with each family and the
// paper's mean interaction matrix. Each must arrive (converged or settled) within 1 mm and
// 0.1 deg, judged on the simulator's camera pose, but dom's Krawtchouk family, which stalls far
// from the goal there as docs/results.md records. Pure luminance crosses the target's plane from
// there (docs/results.md).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "direct_law_cases.h"
#include "run_support.h"
#include "scenario/scenario.h"

namespace pmvs {
namespace {


class DirectLawsRun : public ::testing::TestWithParam<test::DirectLawCase> {};

TEST_P(DirectLawsRun, ArrivesFromThePaperPoseOnTheFreeCamera) {
  std::vector<std::string> sets = GetParam().sets;
  sets.push_back("robot.model=free_camera");
  sets.push_back("output.frame_every=0");
  const Scenario s = ParseScenario(DefaultScenarioText(), "paper_sim_6dof.yaml", sets);
  const test::RunOutcome r = test::RunQuiet(s, std::string("direct_") + GetParam().name);
  if (!GetParam().arrives_at_640) {
    EXPECT_EQ(r.status, "stalled");
    EXPECT_GT(r.t_mm.norm(), 100.0);
    return;
  }
  EXPECT_TRUE(r.status == "converged" || r.status == "settled") << r.status;
  EXPECT_LT(r.t_mm.norm(), 1.0);
  EXPECT_LT(r.r_deg.norm(), 0.1);
}

INSTANTIATE_TEST_SUITE_P(
    Reference, DirectLawsRun,
    ::testing::ValuesIn(test::DirectLawReferenceCases()),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace pmvs
