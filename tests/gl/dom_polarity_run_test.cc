// Hahn moments with the public implementation's polarity (servo.dom.polarity: inverted, the
// default; docs/direct_laws.md, "Polarity") from two poses of the domain_dom campaign where the
// direct polarity with pmvs's preset stalled far from the goal (docs/domain_dom/before/): poses 201
// and 305 of scenarios/campaigns/domain_dom.yaml, its free_camera_hahn and free_camera_hahn_direct
// variants exactly as the campaign runs them (the same overrides, pose text and success
// tolerance, docs/domain_dom/results.csv's `pose` column). Inverted must arrive within the
// campaign's 1 mm and 0.1 deg, judged on the simulator's camera pose; both runs must end as the
// committed campaign's rows say.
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

// docs/domain_dom/results.csv's status of (pose, variant).
std::string CommittedStatus(int pose, const std::string& variant) {
  const std::string csv = test::SourcePath("docs/domain_dom/results.csv");
  const std::vector<std::string> poses = test::CsvColumn(csv, "pose"),
                                 variants = test::CsvColumn(csv, "variant"),
                                 statuses = test::CsvColumn(csv, "status");
  for (size_t i = 0; i < poses.size() && i < variants.size() && i < statuses.size(); ++i) {
    if (poses[i] == std::to_string(pose) && variants[i] == variant) return statuses[i];
  }
  return "";
}

class DomPolarityRun : public ::testing::TestWithParam<int> {};

TEST_P(DomPolarityRun, InvertedHahnArrivesWhereDirectStalled) {
  const int pose = GetParam();
  const campaign::CampaignConfig c =
      campaign::LoadCampaign(test::SourcePath("scenarios/campaigns/domain_dom.yaml"));
  test::RunOutcome out[2];
  const char* variants[2] = {"free_camera_hahn", "free_camera_hahn_direct"};
  const std::vector<campaign::RunSpec> runs = campaign::PlanRuns(c);
  for (int k = 0; k < 2; ++k) {
    const campaign::RunSpec* run = nullptr;
    for (const campaign::RunSpec& r : runs) {
      if (r.pose.index == pose && c.variants[r.variant].name == variants[k]) run = &r;
    }
    ASSERT_NE(run, nullptr) << variants[k];
    std::vector<std::string> sets = campaign::RunSets(c, *run);
    sets.push_back("output.frame_every=0");
    out[k] = test::RunQuiet(LoadScenario(c.base_path, sets),
                            std::string("dom_") + variants[k] + "_" + std::to_string(pose));
    std::printf("[dom] pose %d (dT %s m, dR %s deg), %s: %s after %d frames, %.4f mm, %.5f deg "
                "(the campaign: %s)\n",
                pose, run->pose.dT_text.c_str(), run->pose.dR_text.c_str(), variants[k],
                out[k].status.c_str(), out[k].iterations, out[k].t_mm.norm(), out[k].r_deg.norm(),
                CommittedStatus(pose, variants[k]).c_str());
    EXPECT_EQ(out[k].status, CommittedStatus(pose, variants[k])) << variants[k];
  }
  const test::RunOutcome& inverted = out[0];
  EXPECT_TRUE(inverted.status == "converged" || inverted.status == "settled") << inverted.status;
  EXPECT_LT(inverted.t_mm.norm(), c.success.translation_mm);
  EXPECT_LT(inverted.r_deg.norm(), c.success.rotation_deg);
}

INSTANTIATE_TEST_SUITE_P(DomainDomPoses, DomPolarityRun, ::testing::Values(201, 305),
                         [](const auto& info) { return "pose_" + std::to_string(info.param); });

}  // namespace
}  // namespace pmvs
