// pmvs campaign end to end: 3 shards under GNU parallel merged with campaign-merge equal the
// single-process campaign row for row (wall time aside); --resume after a torn, partial
// results.csv completes it without duplicates; a bad shard or an unknown law is exit code 2 with
// one line, before any run.
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_support.h"
#include "test_support.h"

namespace pmvs {
namespace {

namespace fs = std::filesystem;

int Sh(const std::string& cmd) {
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

// results.csv lines without the last cell (wall_s).
std::vector<std::string> Rows(const std::string& dir) {
  std::vector<std::string> out;
  std::istringstream in(test::Slurp(dir + "/results.csv"));
  for (std::string line; std::getline(in, line);) out.push_back(line.substr(0, line.rfind(',')));
  return out;
}

std::string SmallCampaign(const std::string& dir, const std::string& laws = "[moments]") {
  const std::string path = dir + "/small.yaml";
  std::ofstream(path) << "name: small\n"
                         "base: scenarios/paper_sim_6dof.yaml\n"
                         "set: [texture=textures/natural.png, camera.width=320, camera.height=240]\n"
                         "sampler: {kind: random, shells: 3, per_shell: 2, seed: 7,\n"
                         "          translation_m: [0.005, 0.03], rotation_deg: [1, 5]}\n"
                         "laws: " + laws + "\n"
                         "max_iterations: 40\n"
                         "success: {translation_mm: 1.0, rotation_deg: 0.1}\n";
  return path;
}

const std::string kPmvs = test::PmvsBinary();

class Campaign : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new std::string(test::ScratchDir("campaign"));
    yaml_ = new std::string(SmallCampaign(*dir_));
    single_rc_ = Sh(kPmvs + " campaign " + *yaml_ + " --out " + *dir_ + "/single --jobs 2 --quiet > " +
                    *dir_ + "/single.txt 2>&1");
  }
  static std::string* dir_;
  static std::string* yaml_;
  static int single_rc_;
};
std::string* Campaign::dir_ = nullptr;
std::string* Campaign::yaml_ = nullptr;
int Campaign::single_rc_ = -1;

TEST_F(Campaign, SingleProcess_SixRows_SummaryAndPlot) {
  ASSERT_EQ(single_rc_, 0) << test::Slurp(*dir_ + "/single.txt");
  const auto rows = Rows(*dir_ + "/single");
  ASSERT_EQ(rows.size(), 7u);  // header + 6
  EXPECT_EQ(rows[0].rfind("run_id,seed,shell", 0), 0u);
  std::set<std::string> statuses;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].rfind(std::to_string(i - 1) + ",", 0), 0u) << "sorted by run_id: " << rows[i];
  }
  const std::string summary = test::Slurp(*dir_ + "/single/summary.json");
  EXPECT_NE(summary.find("\"wilson95\""), std::string::npos);
  EXPECT_NE(summary.find("\"success_criterion\""), std::string::npos);
  EXPECT_NE(summary.find("\"complete\": true"), std::string::npos);
  EXPECT_TRUE(fs::exists(*dir_ + "/single/success_vs_displacement.png"))
      << test::Slurp(*dir_ + "/single.txt");
}

TEST_F(Campaign, ThreeShardsUnderParallel_MergeEqualsSingleProcess) {
  ASSERT_EQ(single_rc_, 0);
  if (Sh("command -v parallel > /dev/null") != 0) GTEST_SKIP() << "GNU parallel is not installed";
  const std::string d = *dir_;
  ASSERT_EQ(Sh("parallel --will-cite -j 3 " + kPmvs + " campaign " + *yaml_ + " --out " + d +
               "/shard{} --shard {}/3 --jobs 1 --quiet --no-plot ::: 0 1 2 > " + d +
               "/shards.txt 2>&1"),
            0)
      << test::Slurp(d + "/shards.txt");
  for (int i = 0; i < 3; ++i) EXPECT_EQ(Rows(d + "/shard" + std::to_string(i)).size(), 3u);
  ASSERT_EQ(Sh(kPmvs + " campaign-merge " + d + "/shard0 " + d + "/shard1 " + d + "/shard2 --out " +
               d + "/merged --no-plot > " + d + "/merge.txt 2>&1"),
            0)
      << test::Slurp(d + "/merge.txt");
  EXPECT_EQ(Rows(d + "/merged"), Rows(d + "/single"));
  EXPECT_NE(test::Slurp(d + "/merged/summary.json").find("\"complete\": true"), std::string::npos);
}

TEST_F(Campaign, ResumeAfterTornPartialResults_NoDuplicates) {
  ASSERT_EQ(single_rc_, 0);
  const std::string d = *dir_ + "/resumed";
  fs::create_directories(d);
  fs::copy_file(*dir_ + "/single/campaign.json", d + "/campaign.json");
  // Rows 0 and 3 finished, then a torn row: what a crash mid-append would leave.
  const auto lines = [&] {
    std::vector<std::string> v;
    std::istringstream in(test::Slurp(*dir_ + "/single/results.csv"));
    for (std::string l; std::getline(in, l);) v.push_back(l);
    return v;
  }();
  std::ofstream(d + "/results.csv") << lines[0] << "\n" << lines[1] << "\n" << lines[4] << "\n"
                                    << lines[2].substr(0, 20);
  // A row is kept only with its run's summary.json.
  for (const char* run : {"/runs/000000", "/runs/000003"}) {
    fs::create_directories(d + run);
    fs::copy_file(*dir_ + "/single" + run + "/summary.json", d + run + "/summary.json");
  }
  // Without --resume a used folder is refused.
  EXPECT_EQ(Sh(kPmvs + " campaign " + *yaml_ + " --out " + d + " --quiet > /dev/null 2>&1"), 2);
  ASSERT_EQ(Sh(kPmvs + " campaign " + *yaml_ + " --out " + d + " --resume --jobs 2 --no-plot > " +
               *dir_ + "/resume.txt 2>&1"),
            0)
      << test::Slurp(*dir_ + "/resume.txt");
  EXPECT_NE(test::Slurp(*dir_ + "/resume.txt").find("6 runs, 2 done, 4 to run"), std::string::npos)
      << test::Slurp(*dir_ + "/resume.txt");
  EXPECT_EQ(Rows(d), Rows(*dir_ + "/single"));
  // Resuming a finished campaign runs nothing and changes nothing.
  ASSERT_EQ(Sh(kPmvs + " campaign " + *yaml_ + " --out " + d + " --resume --no-plot > " + *dir_ +
               "/resume2.txt 2>&1"),
            0);
  EXPECT_NE(test::Slurp(*dir_ + "/resume2.txt").find("6 done, 0 to run"), std::string::npos);
  EXPECT_EQ(Rows(d), Rows(*dir_ + "/single"));
}

// --resume keeps a row only with its run's complete summary.json recording the same outcome
// (docs/campaigns.md): a run whose summary.json is gone or cut short, a `crashed` row whose
// summary.json says otherwise, and a row whose iterations its summary.json contradicts run again,
// and the rows then equal those of the uninterrupted campaign; the other runs are not touched.
TEST_F(Campaign, ResumeRerunsRunsWithoutACompleteSummary) {
  ASSERT_EQ(single_rc_, 0);
  const std::string d = *dir_ + "/summaries";
  fs::copy(*dir_ + "/single", d, fs::copy_options::recursive);
  std::vector<std::string> lines;
  {
    std::istringstream in(test::Slurp(d + "/results.csv"));
    for (std::string l; std::getline(in, l);) lines.push_back(l);
  }
  ASSERT_EQ(lines.size(), 7u);
  const auto with_cell = [](std::string line, int index, const std::string& value) {
    std::size_t at = 0;
    for (int i = 0; i < index; ++i) at = line.find(',', at) + 1;
    return line.replace(at, line.find(',', at) - at, value);
  };
  fs::remove(d + "/runs/000001/summary.json");
  const std::string s4 = test::Slurp(d + "/runs/000004/summary.json");
  std::ofstream(d + "/runs/000004/summary.json", std::ios::trunc) << s4.substr(0, s4.size() / 2);
  // Run 2 as a crashed row (status, success, final errors, causes), its summary.json in place.
  std::string crashed = lines[3];
  for (const auto& [cell, value] : std::vector<std::pair<int, std::string>>{
           {14, "crashed"}, {15, "0"}, {16, "nan"}, {17, "nan"}, {18, "nan"},
           {22, "crashed"}, {23, "crashed"}}) {
    crashed = with_cell(crashed, cell, value);
  }
  {
    std::ofstream out(d + "/results.csv", std::ios::trunc);
    out << lines[0] << "\n" << lines[1] << "\n" << lines[2] << "\n" << crashed << "\n"
        << lines[4] << "\n" << lines[5] << "\n" << with_cell(lines[6], 19, "7") << "\n";
  }
  const auto kept_time = fs::last_write_time(d + "/runs/000000/summary.json");
  const auto kept_time3 = fs::last_write_time(d + "/runs/000003/summary.json");
  ASSERT_EQ(Sh(kPmvs + " campaign " + *yaml_ + " --out " + d + " --resume --jobs 2 --no-plot > " +
               d + ".txt 2>&1"),
            0)
      << test::Slurp(d + ".txt");
  const std::string said = test::Slurp(d + ".txt");
  EXPECT_NE(said.find("6 runs, 2 done, 4 to run"), std::string::npos) << said;
  EXPECT_NE(said.find("run 1 runs again: runs/000001/summary.json is missing or incomplete"),
            std::string::npos)
      << said;
  EXPECT_NE(said.find("run 4 runs again: runs/000004/summary.json is missing or incomplete"),
            std::string::npos)
      << said;
  EXPECT_NE(said.find("run 2 runs again: runs/000002/summary.json says "), std::string::npos)
      << said;
  EXPECT_NE(said.find("run 5 runs again: runs/000005/summary.json records another outcome"),
            std::string::npos)
      << said;
  EXPECT_EQ(Rows(d), Rows(*dir_ + "/single"));
  EXPECT_EQ(test::Slurp(d + "/results.csv").find("crashed"), std::string::npos);
  EXPECT_EQ(fs::last_write_time(d + "/runs/000000/summary.json"), kept_time) << "run 0 ran again";
  EXPECT_EQ(fs::last_write_time(d + "/runs/000003/summary.json"), kept_time3) << "run 3 ran again";
}

// --resume trusts only its own campaign (docs/reliability.md, "Campaigns"): without campaign.json,
// or with a row whose id is not one of the campaign's, is there twice with other results, or has
// another pose than the plan's for its id, it is refused with one line naming the row, before any
// run and without changing the folder.
TEST_F(Campaign, ResumeRefusesRowsOfAnotherCampaign) {
  ASSERT_EQ(single_rc_, 0);
  std::vector<std::string> lines;
  {
    std::istringstream in(test::Slurp(*dir_ + "/single/results.csv"));
    for (std::string l; std::getline(in, l);) lines.push_back(l);
  }
  ASSERT_EQ(lines.size(), 7u);
  // The line with its cell `index` (0-based; results.csv has no quoted cells) set to `value`.
  const auto with_cell = [](std::string line, int index, const std::string& value) {
    std::size_t at = 0;
    for (int i = 0; i < index; ++i) at = line.find(',', at) + 1;
    return line.replace(at, line.find(',', at) - at, value);
  };
  struct Bad {
    const char* name;
    bool meta;
    std::string rows, expected;
  };
  const std::vector<Bad> cases = {
      {"no_meta", false, lines[1] + "\n", "campaign.json: missing"},
      {"negative_id", true, with_cell(lines[1], 0, "-1") + "\n",
       "line 2: run -1 is not a run of this campaign"},
      {"id_past_the_end", true, lines[1] + "\n" + with_cell(lines[1], 0, "6") + "\n",
       "line 3: run 6 is not a run of this campaign"},
      // Run 2 of the plan with another pose: dT_x (cell 6) changed in the 4th decimal.
      {"other_pose", true, lines[1] + "\n" + with_cell(lines[3], 6, "0.012345") + "\n",
       "line 3: run 2 has another law, variant or pose"},
      // Run 0 again with the same result and another wall time (kept once), then with another
      // final error (cell 16).
      {"twice_differing", true,
       lines[1] + "\n" + with_cell(lines[1], 27, "999.000") + "\n" +
           with_cell(lines[1], 16, "123") + "\n",
       "line 4: run 0 is there twice, with different results"},
  };
  for (const Bad& b : cases) {
    const std::string d = *dir_ + "/foreign_" + b.name;
    fs::create_directories(d);
    if (b.meta) fs::copy_file(*dir_ + "/single/campaign.json", d + "/campaign.json");
    const std::string results = lines[0] + "\n" + b.rows;
    std::ofstream(d + "/results.csv") << results;
    EXPECT_EQ(Sh(kPmvs + " campaign " + *yaml_ + " --out " + d + " --resume --jobs 2 --no-plot > " +
                 d + ".out 2> " + d + ".err"),
              2)
        << b.name << ": " << test::Slurp(d + ".err");
    const std::string err = test::Slurp(d + ".err");
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << b.name << ": " << err;
    EXPECT_NE(err.find(b.expected), std::string::npos) << b.name << ": " << err;
    EXPECT_EQ(test::Slurp(d + "/results.csv"), results) << b.name;
    EXPECT_FALSE(fs::exists(d + "/runs")) << b.name << ": a run was started";
  }
}

TEST(CampaignErrors, ShardOutOfRange_ExitTwo_OneLine) {
  const std::string d = test::ScratchDir("campaign_err");
  const std::string yaml = SmallCampaign(d);
  EXPECT_EQ(Sh(kPmvs + " campaign " + yaml + " --out " + d + "/out --shard 3/3 > " + d +
               "/err.txt 2>&1"),
            2);
  const std::string err = test::Slurp(d + "/err.txt");
  EXPECT_NE(err.find("--shard 3/3"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_FALSE(fs::exists(d + "/out"));
}

TEST(CampaignErrors, UnknownLaw_ExitTwo_BeforeAnyRun) {
  const std::string d = test::ScratchDir("campaign_law");
  const std::string yaml = SmallCampaign(d, "[moments, no_such_law]");
  EXPECT_EQ(Sh(kPmvs + " campaign " + yaml + " --out " + d + "/out > " + d + "/err.txt 2>&1"), 2);
  const std::string err = test::Slurp(d + "/err.txt");
  EXPECT_NE(err.find("laws[1]: unknown law \"no_such_law\""), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_FALSE(fs::exists(d + "/out"));
}

// A law variant (pmvs laws) is a law of a campaign: its runs carry the variant's --set lines, and
// an unknown variant name is refused with the registered names listed, before any run.
TEST(CampaignLawVariants, RunWithTheirSetsAndUnknownOnesAreRefused) {
  const std::string d = test::ScratchDir("campaign_variants");
  const std::string yaml = SmallCampaign(d, "[pgm_fixed, dom_krawtchouk]");
  const int rc = Sh(kPmvs + " campaign " + yaml + " --out " + d + "/out --shard 0/3 --jobs 2 " +
                    "--quiet --set max_iterations=5 > " + d + "/out.txt 2>&1");
  EXPECT_TRUE(rc == 0 || rc == 1) << test::Slurp(d + "/out.txt");
  const std::vector<std::string> laws = test::CsvColumn(d + "/out/results.csv", "law");
  EXPECT_EQ(laws, (std::vector<std::string>{"pgm_fixed", "dom_krawtchouk", "pgm_fixed",
                                            "dom_krawtchouk"}));
  for (const auto& [run, key, value] : {std::tuple{"000000", "pgm", "spread"},
                                        std::tuple{"000003", "dom", "family"}}) {
    const nlohmann::json sc = nlohmann::json::parse(
        test::Slurp(d + "/out/runs/" + run + "/summary.json"))["scenario"]["servo"];
    EXPECT_EQ(sc[key][value], run == std::string("000000") ? "fixed" : "krawtchouk") << run;
  }
  const std::string bad = SmallCampaign(d, "[pgm_nope]");
  EXPECT_EQ(Sh(kPmvs + " campaign " + bad + " --out " + d + "/bad > " + d + "/err.txt 2>&1"), 2);
  const std::string err = test::Slurp(d + "/err.txt");
  EXPECT_NE(err.find("unknown law \"pgm_nope\""), std::string::npos) << err;
  EXPECT_NE(err.find("pgm_fixed"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(d + "/bad"));
}

TEST(CampaignErrors, UnknownKey_NamesFileAndPath) {
  const std::string d = test::ScratchDir("campaign_key");
  const std::string yaml = SmallCampaign(d);
  EXPECT_EQ(Sh(kPmvs + " campaign " + yaml + " --out " + d + "/out --set sampler.shels=3 > " + d +
               "/err.txt 2>&1"),
            2);
  EXPECT_NE(test::Slurp(d + "/err.txt").find("sampler.shels"), std::string::npos) << test::Slurp(d + "/err.txt");
  EXPECT_EQ(Sh(kPmvs + " campaign " + yaml + " --out " + d + "/out --set sampler.per_shell=0 > " +
               d + "/err2.txt 2>&1"),
            2);
  EXPECT_NE(test::Slurp(d + "/err2.txt").find("sampler.per_shell"), std::string::npos);
}

// attribution: counterfactual (docs/stop_rules.md, "Failure causes"): turns about the optical
// axis on the gantry, whose wrist stops at +-170 deg. Every failed run is run again from its pose
// on the free camera; its cause is robot exactly when the free camera succeeds. From -150 deg with
// full-turn alpha the gantry hits its limit and the free camera arrives (robot); from -100 deg with
// half-turn alpha the law turns the camera the wrong way round, into the limit on the gantry and
// to a false minimum on the free camera (law), although |e| was falling into the limit, which the
// inference alone reads as the robot's.
TEST(CampaignAttribution, ACounterfactualOnTheFreeCameraProvesTheCause) {
  const std::string d = test::ScratchDir("campaign_counterfactual");
  std::ofstream(d + "/cf.yaml")
      << "name: cf\n"
         "base: scenarios/paper_sim_6dof.yaml\n"
         "set: [texture=textures/natural.png, camera.width=160, camera.height=120]\n"
         "sampler: {kind: list, poses: [[0, 0, 0, 0, 0, -150], [0, 0, 0, 0, 0, -100]]}\n"
         "laws: [moments]\n"
         "variants: [{name: full, set: [servo.moments.alpha=full_turn]},\n"
         "           {name: half, set: [servo.moments.alpha=half_turn]}]\n"
         "attribution: counterfactual\n"
         "max_iterations: 1500\n";
  ASSERT_EQ(Sh(kPmvs + " campaign " + d + "/cf.yaml --out " + d + "/out --jobs 2 --quiet --no-plot > " +
               d + "/out.txt 2>&1"),
            0)
      << test::Slurp(d + "/out.txt");
  std::istringstream in(test::Slurp(d + "/out/results.csv"));
  std::string line;
  std::getline(in, line);
  std::vector<std::string> head;
  {
    std::stringstream hs(line);
    for (std::string c; std::getline(hs, c, ',');) head.push_back(c);
  }
  auto col = [&](const std::string& n) {
    return static_cast<size_t>(std::find(head.begin(), head.end(), n) - head.begin());
  };
  std::map<int, std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> c;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) c.push_back(x);
    ASSERT_EQ(c.size(), head.size()) << line;
    for (const char* k : {"status", "success", "cause", "cause_inferred", "free_camera_status",
                          "free_camera_success", "robot"})
      rows[std::stoi(c[0])][k] = c[col(k)];
  }
  ASSERT_EQ(rows.size(), 4u);
  int counterfactuals = 0;
  for (auto& [id, r] : rows) {
    std::printf("[cf] run %d: %s, cause %s (inferred %s), free camera: %s\n", id,
                r["status"].c_str(), r["cause"].c_str(), r["cause_inferred"].c_str(),
                r["free_camera_status"].c_str());
    EXPECT_EQ(r["robot"], "gantry");
    if (r["success"] == "1") {
      EXPECT_EQ(r["cause"], "none");
      EXPECT_EQ(r["free_camera_status"], "") << "no counterfactual for a success";
      continue;
    }
    ++counterfactuals;
    ASSERT_NE(r["free_camera_success"], "") << "run " << id;
    EXPECT_EQ(r["cause"] == "robot", r["free_camera_success"] == "1") << "run " << id;
    const std::string sub = d + "/out/runs/" + std::string(6 - std::to_string(id).size(), '0') +
                            std::to_string(id) + "/free_camera/summary.json";
    const std::string summary = test::Slurp(sub);
    EXPECT_NE(summary.find("\"robot_model\": \"free_camera\""), std::string::npos) << sub;
  }
  EXPECT_GE(counterfactuals, 2);
  // run id = pose * 2 + variant: 0 = -150 deg full turn, 3 = -100 deg half turn.
  EXPECT_EQ(rows[0]["status"], "joint_limit");
  EXPECT_EQ(rows[0]["cause"], "robot");
  EXPECT_EQ(rows[3]["status"], "joint_limit");
  EXPECT_EQ(rows[3]["cause"], "law");
  EXPECT_EQ(rows[3]["free_camera_status"], "settled_off_goal");
}

}  // namespace
}  // namespace pmvs
