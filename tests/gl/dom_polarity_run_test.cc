// Hahn moments with the public implementation's polarity (servo.dom.polarity: inverted,
// docs/direct_laws.md, "Polarity") from two poses of the domain_dom campaign where pmvs's direct
// polarity stalls far from the goal: poses 201 and 305 of scenarios/campaigns/domain_dom.yaml,
// its free_camera_hahn variant exactly as the campaign runs it (the same overrides, pose text and
// success tolerance, docs/domain_dom/results.csv's `pose` column), then with the polarity
// inverted. Direct must fail there as the campaign recorded (more than 100 mm off), inverted must
// arrive within the campaign's 1 mm and 0.1 deg, judged on the simulator's camera pose.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "campaign/campaign_config.h"
#include "campaign/campaign_plan.h"
#include "run_support.h"
#include "scenario/scenario.h"

namespace pmvs {
namespace {

class DomPolarityRun : public ::testing::TestWithParam<int> {};

TEST_P(DomPolarityRun, InvertedHahnArrivesWhereDirectStalls) {
  const int pose = GetParam();
  const campaign::CampaignConfig c =
      campaign::LoadCampaign(test::SourcePath("scenarios/campaigns/domain_dom.yaml"));
  const campaign::RunSpec* run = nullptr;
  const std::vector<campaign::RunSpec> runs = campaign::PlanRuns(c);
  for (const campaign::RunSpec& r : runs) {
    if (r.pose.index == pose && c.variants[r.variant].name == "free_camera_hahn") run = &r;
  }
  ASSERT_NE(run, nullptr);
  std::vector<std::string> sets = campaign::RunSets(c, *run);
  sets.push_back("output.frame_every=0");
  const test::RunOutcome direct =
      test::RunQuiet(LoadScenario(c.base_path, sets), "dom_direct_" + std::to_string(pose));
  sets.push_back("servo.dom.polarity=inverted");
  const test::RunOutcome inverted =
      test::RunQuiet(LoadScenario(c.base_path, sets), "dom_inverted_" + std::to_string(pose));
  std::printf("[dom] pose %d (dT %s m, dR %s deg): direct %s after %d frames, %.1f mm; inverted "
              "%s after %d frames, %.4f mm, %.5f deg\n",
              pose, run->pose.dT_text.c_str(), run->pose.dR_text.c_str(), direct.status.c_str(),
              direct.iterations, direct.t_mm.norm(), inverted.status.c_str(), inverted.iterations,
              inverted.t_mm.norm(), inverted.r_deg.norm());
  EXPECT_GT(direct.t_mm.norm(), 100.0);
  EXPECT_TRUE(inverted.status == "converged" || inverted.status == "settled") << inverted.status;
  EXPECT_LT(inverted.t_mm.norm(), c.success.translation_mm);
  EXPECT_LT(inverted.r_deg.norm(), c.success.rotation_deg);
}

INSTANTIATE_TEST_SUITE_P(DomainDomPoses, DomPolarityRun, ::testing::Values(201, 305),
                         [](const auto& info) { return "pose_" + std::to_string(info.param); });

}  // namespace
}  // namespace pmvs
