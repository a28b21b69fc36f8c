// Every scenario and campaign shipped under scenarios/ loads: the strict parser accepts it (no
// unknown key, type or range error), and for a campaign every law x variant scenario of its first
// pose loads with its overrides, as `pmvs campaign` checks before its first run (a campaign on an
// optional photograph not yet fetched must fail with that texture's "file not found"). A key renamed in
// the parser without its files, or a file edited by hand into an error, fails here.
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "campaign/campaign_config.h"
#include "campaign/campaign_plan.h"
#include "scenario/scenario.h"
#include "test_support.h"

namespace pmvs {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> ShippedYaml(bool campaigns) {
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(test::SourcePath("scenarios"))) {
    if (!e.is_regular_file() || e.path().extension() != ".yaml") continue;
    const bool in_campaigns = e.path().parent_path().filename() == "campaigns";
    if (in_campaigns == campaigns) out.push_back(e.path());
  }
  return out;
}

TEST(ShippedScenarios, EveryScenarioLoads) {
  const std::vector<fs::path> files = ShippedYaml(false);
  EXPECT_GE(files.size(), 40u);  // paper_*, robustness/*, ...
  for (const fs::path& p : files) {
    try {
      const Scenario s = LoadScenario(p.string());
      EXPECT_FALSE(s.name.empty()) << p;
    } catch (const std::exception& e) {
      ADD_FAILURE() << p << ": " << e.what();
    }
  }
}

// The real photographs scripts/fetch-textures copies from Debian packages (not in the repository).
const std::vector<const char*> kOptionalTextures = {"textures/klimt.png", "textures/graf1.png"};

TEST(ShippedScenarios, EveryCampaignAndItsRunsLoad) {
  const std::vector<fs::path> files = ShippedYaml(true);
  EXPECT_GE(files.size(), 4u);
  const fs::path cwd = fs::current_path();
  fs::current_path(test::SourcePath(""));  // campaigns name their base relative to the repository
  for (const fs::path& p : files) {
    try {
      const campaign::CampaignConfig c = campaign::LoadCampaign(p.string());
      int checked = 0;
      for (const campaign::RunSpec& r : campaign::PlanRuns(c)) {
        if (r.pose.index != 0) continue;
        LoadScenario(c.base_path, campaign::RunSets(c, r));
        ++checked;
      }
      EXPECT_EQ(checked, static_cast<int>(c.laws.size() * c.variants.size())) << p;
    } catch (const std::exception& e) {
      // A campaign on one of the optional photographs (scripts/fetch-textures) loads only once it
      // is fetched; before, it must fail with the clear "file not found" naming that texture.
      const std::string what = e.what();
      const bool optional_missing =
          std::any_of(kOptionalTextures.begin(), kOptionalTextures.end(), [&](const char* t) {
            return what.find(std::string(t) + ": texture: file not found") != std::string::npos &&
                   !fs::exists(test::SourcePath(t));
          });
      if (!optional_missing) ADD_FAILURE() << p << ": " << what;
    }
  }
  fs::current_path(cwd);
}

// A campaign's `laws` may name law variants (pmvs laws): each run then loads with the variant's
// --set lines, and a campaign variant's own set comes after them.
TEST(ShippedScenarios, ACampaignRunsLawVariantsWithTheirSets) {
  const fs::path cwd = fs::current_path();
  fs::current_path(test::SourcePath(""));
  campaign::CampaignConfig c = campaign::ParseCampaign(
      "base: scenarios/paper_sim_6dof.yaml\n"
      "laws: [pgm, pgm_fixed, dom_krawtchouk]\n"
      "sampler: {kind: random, shells: 1, per_shell: 1}\n"
      "variants: [{name: a}, {name: b, set: [servo.dom.family=tchebichef]}]\n",
      "x.yaml");
  std::vector<std::string> seen;
  for (const campaign::RunSpec& r : campaign::PlanRuns(c)) {
    const Scenario s = LoadScenario(c.base_path, campaign::RunSets(c, r));
    const nlohmann::json servo = ToJson(s)["servo"];
    const std::string law = c.laws[r.law], variant = c.variants[r.variant].name;
    seen.push_back(law + "/" + variant + ": " + s.servo.law + " " +
                   servo["pgm"]["spread"].get<std::string>() + " " +
                   servo["dom"]["family"].get<std::string>());
  }
  fs::current_path(cwd);
  const std::vector<std::string> expected = {
      "pgm/a: pgm extended hahn",           "pgm/b: pgm extended tchebichef",
      "pgm_fixed/a: pgm fixed hahn",        "pgm_fixed/b: pgm fixed tchebichef",
      "dom_krawtchouk/a: dom extended krawtchouk", "dom_krawtchouk/b: dom extended tchebichef"};
  EXPECT_EQ(seen, expected);
}

}  // namespace
}  // namespace pmvs
