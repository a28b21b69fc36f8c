// Every registry, walked entry by entry: each entry is documented and parses. The registries are
// the features (src/features/feature_list.inc), the servo laws (src/control/law_list.inc), the
// perturbations (src/perturb/perturbation_list.inc), the robot models (src/robot/robot_list.inc),
// the subcommands (src/app/command_list.inc, through the binary's help) and the run statuses
// (src/loop/run_status.cc).
// tests/gl/registry_runs_test.cc runs each entry.
#include <algorithm>

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "control/law_variants.h"
#include "control/servo_law.h"
#include "core/error.h"
#include "features/feature.h"
#include "loop/run_status.h"
#include "perturb/perturbations.h"
#include "plant/servo_plant.h"
#include "robot/robot_model.h"
#include "scenario/scenario.h"
#include "schema_support.h"
#include "test_support.h"

namespace pmvs {
namespace {

using nlohmann::json;

const std::string kScenarioDoc = test::SourcePath("scenarios/README.md");
const std::string kReadme = test::SourcePath("README.md");

TEST(Registries, FeaturesAreDocumentedAndParse) {
  const std::string row = test::TableRow(kScenarioDoc, "features");
  ASSERT_FALSE(row.empty()) << "no `features` row in scenarios/README.md";
  ASSERT_GE(FeatureRegistry().size(), 11u);
  for (const FeatureInfo& f : FeatureRegistry()) {
    EXPECT_TRUE(test::HasWord(row, f.name)) << f.name << " is not in the servo.features row";
    const Scenario s = ParseScenario("", "x.yaml", {"servo.features=[" + f.name + "]"});
    EXPECT_EQ(s.servo.features, std::vector<std::string>{f.name});
  }
  for (const std::string& name : PaperFeatureNames()) EXPECT_NO_THROW(FindFeature(name));
}

TEST(Registries, LawsAreDocumentedAndParse) {
  const std::string row = test::TableRow(kScenarioDoc, "law");
  ASSERT_FALSE(row.empty()) << "no `law` row in scenarios/README.md";
  const test::DocSections doc(kScenarioDoc);
  ASSERT_GE(ServoLawRegistry().size(), 4u);
  for (const ServoLawInfo& law : ServoLawRegistry()) {
    EXPECT_NE(row.find("`" + law.name + "`"), std::string::npos)
        << law.name << " is not in the row";
    EXPECT_FALSE(law.description.empty()) << law.name;
    const Scenario s = ParseScenario("", "x.yaml", {"servo.law=" + law.name});
    EXPECT_NO_THROW(MakeServoLaw(s.servo)) << law.name;
    if (law.params_key.empty()) continue;
    // The law's own block is in the dump and documented under servo.
    EXPECT_TRUE(ToJson(s)["servo"].contains(law.params_key)) << law.name;
    EXPECT_TRUE(doc.Documents("servo." + law.params_key))
        << law.name << "'s servo." << law.params_key;
  }
}

// Every law variant (control/law_variants.h) is a law of the registry at its defaults, or one
// name of the key its line names: the scenario it sets parses, holds that name, and makes a law.
// Each law appears once at its defaults; pgm's spreads and dom's families are all there.
TEST(Registries, LawVariantsAreTheLawsAndTheNamesOfTheirKeys) {
  std::vector<std::string> names;
  for (const LawVariant& v : LawVariants()) {
    names.push_back(v.name);
    ASSERT_FALSE(v.sets.empty()) << v.name;
    EXPECT_EQ(v.sets.front(), "servo.law=" + v.law) << v.name;
    const Scenario s = ParseScenario("", "x.yaml", v.sets);
    EXPECT_EQ(s.servo.law, v.law);
    EXPECT_NO_THROW(MakeServoLaw(s.servo)) << v.name;
    if (v.sets.size() == 1) {
      EXPECT_EQ(v.name, v.law);
      continue;
    }
    ASSERT_EQ(v.sets.size(), 2u) << v.name;
    const std::string& set = v.sets[1];  // servo.<block>.<key>=<name>
    const std::string value = set.substr(set.find('=') + 1);
    EXPECT_EQ(v.name, v.law + "_" + value);
    const std::string key = set.substr(0, set.find('=')).substr(std::string("servo.").size());
    const json dumped = ToJson(s)["servo"][key.substr(0, key.find('.'))][key.substr(key.find('.') + 1)];
    EXPECT_EQ(dumped, value) << set;
  }
  for (const std::string& n : names) EXPECT_EQ(std::count(names.begin(), names.end(), n), 1) << n;
  for (const ServoLawInfo& law : ServoLawRegistry()) {
    EXPECT_EQ(std::count(names.begin(), names.end(), law.name), 1) << law.name;
  }
  for (const char* n : {"pgm_fixed", "dom_tchebichef", "dom_krawtchouk"}) {
    EXPECT_EQ(std::count(names.begin(), names.end(), n), 1) << n;
  }
  EXPECT_EQ(std::count(names.begin(), names.end(), "pgm_extended"), 0);  // pgm's default
  EXPECT_EQ(std::count(names.begin(), names.end(), "dom_hahn"), 0);      // dom's default
}

TEST(Registries, PerturbationsAreDocumentedWithExamplesThatParse) {
  const test::DocSections doc(kScenarioDoc);
  const json defaults = ToJson(ParseScenario("", "x.yaml"))["perturbations"];
  const std::vector<std::string> names = PerturbationNames();
  ASSERT_GE(names.size(), 8u);
  for (const std::string& key : names) {
    const std::string path = "perturbations." + key;
    EXPECT_TRUE(doc.Documents(path)) << path << " has no heading in scenarios/README.md";
    const std::vector<std::string> examples = doc.YamlBlocks(path);
    EXPECT_FALSE(examples.empty()) << path << " has no ```yaml example";
    for (const std::string& yaml : examples) {
      Scenario s;
      ASSERT_NO_THROW(s = ParseScenario(yaml, "example.yaml")) << path << ":\n" << yaml;
      EXPECT_NE(ToJson(s)["perturbations"].value(key, json()), defaults.value(key, json()))
          << path << "'s example leaves it at its default:\n"
          << yaml;
    }
  }
}

TEST(Registries, RobotModelsAreDocumentedAndParse) {
  const std::string row = test::TableRow(kScenarioDoc, "robot.model");
  ASSERT_FALSE(row.empty()) << "no `robot.model` row in scenarios/README.md";
  ASSERT_GE(RobotModelRegistry().size(), 2u);
  for (const RobotModelInfo& robot : RobotModelRegistry()) {
    EXPECT_NE(row.find("`" + robot.name + "`"), std::string::npos) << robot.name;
    EXPECT_FALSE(robot.description.empty()) << robot.name;
    EXPECT_TRUE(std::ifstream(test::SourcePath("models/" + robot.mjcf)).good()) << robot.mjcf;
    const Scenario s = ParseScenario("", "x.yaml", {"robot.model=" + robot.name});
    EXPECT_EQ(s.robot.model, robot.name);
  }
}

// The subcommands as the binary has them: the "Subcommands:" part of `pmvs --help`.
std::vector<std::string> Subcommands() {
  const std::string dir = test::ScratchDir("registries_help");
  EXPECT_EQ(test::RunPmvs({"--help"}, {}, dir + "/help.txt", dir + "/help.txt"), 0);
  std::istringstream help(test::Slurp(dir + "/help.txt"));
  std::vector<std::string> names;
  bool in_list = false;
  for (std::string line; std::getline(help, line);) {
    if (line.rfind("Subcommands:", 0) == 0) {
      in_list = true;
    } else if (in_list && line.size() > 2 && line[0] == ' ') {
      std::istringstream words(line);
      std::string name;
      words >> name;
      names.push_back(name);
    }
  }
  return names;
}

// Every robot.model value has its plant from the plant registry (plant/plant_list.inc), each
// plant is in docs/architecture.md's plant table, and an unknown model is refused naming the key.
TEST(Registries, EveryRobotModelHasAPlant) {
  const std::string arch = test::Slurp(test::SourcePath("docs/architecture.md"));
  ASSERT_GE(PlantRegistry().size(), 2u);
  for (const PlantInfo& p : PlantRegistry()) {
    EXPECT_FALSE(p.description.empty()) << p.name;
    EXPECT_NE(arch.find("`" + p.name + "`"), std::string::npos) << p.name;
  }
  for (const std::string& model : RobotModelNames()) {
    const PlantInfo& p = PlantFor(model);
    EXPECT_EQ(p.name, model == "raycast" ? "raycast" : "mujoco") << model;
  }
  EXPECT_TRUE(PlantFor("raycast").threads);
  EXPECT_FALSE(PlantFor("gantry").threads);
  try {
    PlantFor("no_such_robot");
    ADD_FAILURE() << "no_such_robot has a plant";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("robot.model"), std::string::npos) << e.what();
  }
}

TEST(Registries, CommandsAreDocumentedAndParse) {
  const std::vector<std::string> names = Subcommands();
  std::ifstream list(test::SourcePath("src/app/command_list.inc"));
  std::size_t lines = 0;
  for (std::string line; std::getline(list, line);) lines += line.rfind("PMVS_COMMAND(", 0) == 0;
  EXPECT_EQ(names.size(), lines) << "pmvs --help and command_list.inc disagree";
  const std::string readme = test::Slurp(kReadme);
  const std::string dir = test::ScratchDir("registries_commands");
  for (const std::string& name : names) {
    EXPECT_NE(readme.find("| `pmvs " + name + " "), std::string::npos)
        << "pmvs " << name << " is not in the README's command table";
    const std::string out = dir + "/" + name + ".txt";
    EXPECT_EQ(test::RunPmvs({name, "--help"}, {}, out, out), 0) << test::Slurp(out);
  }
}

TEST(Registries, RunStatusesAreDocumented) {
  ASSERT_GE(RunStatusTable().size(), 9u);
  for (const RunStatusInfo& s : RunStatusTable()) {
    EXPECT_FALSE(test::TableRow(test::SourcePath("docs/reliability.md"), s.name).empty())
        << s.name << " is not in docs/reliability.md's status table";
    EXPECT_STREQ(RunStatusName(s.status), s.name);
  }
}

}  // namespace
}  // namespace pmvs
