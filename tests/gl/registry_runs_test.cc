// Every registry entry runs: each feature, each servo law, each robot model and each perturbation
// (with the example scenarios/README.md gives for it) in a short servo run of the default scenario
// at 160x120. A run must get through its frames or stop with a status, without an error;
// tests/unit/registries_test.cc checks that each entry is documented and parses.
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "control/servo_law.h"
#include "features/feature.h"
#include "perturb/perturbations.h"
#include "robot/robot_model.h"
#include "run_support.h"
#include "scenario/scenario.h"
#include "schema_support.h"
#include "test_support.h"

namespace pmvs {
namespace {

const std::vector<std::string> kShort = {"camera.width=160", "camera.height=120",
                                         "servo.max_iterations=15", "output.frame_every=0"};

Scenario Short(const std::string& yaml, std::vector<std::string> sets) {
  sets.insert(sets.begin(), kShort.begin(), kShort.end());
  return ParseScenario(yaml.empty() ? DefaultScenarioText() : yaml, "registry_run.yaml", sets);
}

std::string Header(const std::string& dir) {
  std::ifstream in(dir + "/log.csv");
  std::string line;
  std::getline(in, line);
  return line;
}

TEST(RegistryRuns, EveryFeature) {
  for (const FeatureInfo& f : FeatureRegistry()) {
    // The paper's six and the feature: as many rows as DOF or more, so L has full rank.
    std::string list = f.name;
    for (const std::string& p : PaperFeatureNames()) list += p == f.name ? "" : "," + p;
    const Scenario s = Short("", {"servo.features=[" + list + "]"});
    test::RunOutcome r;
    ASSERT_NO_THROW(r = test::RunQuiet(s, "registry_feature_" + f.name)) << f.name;
    EXPECT_GE(r.iterations, 1) << f.name;
    EXPECT_NE(r.status, "non_finite") << f.name;
    EXPECT_TRUE(test::HasWord(Header(r.dir), "s_" + f.name)) << f.name << ": " << Header(r.dir);
  }
}

TEST(RegistryRuns, EveryLaw) {
  for (const ServoLawInfo& law : ServoLawRegistry()) {
    const Scenario s = Short("", {"servo.law=" + law.name});
    test::RunOutcome r;
    ASSERT_NO_THROW(r = test::RunQuiet(s, "registry_law_" + law.name)) << law.name;
    EXPECT_EQ(r.iterations, 15) << law.name << " stopped early: " << r.status;
  }
}

TEST(RegistryRuns, EveryRobotModel) {
  for (const RobotModelInfo& robot : RobotModelRegistry()) {
    const Scenario s = Short("", {"robot.model=" + robot.name});
    test::RunOutcome r;
    ASSERT_NO_THROW(r = test::RunQuiet(s, "registry_robot_" + robot.name)) << robot.name;
    EXPECT_EQ(r.iterations, 15) << robot.name << " stopped early: " << r.status;
  }
}

TEST(RegistryRuns, EveryPerturbationExample) {
  const test::DocSections doc(test::SourcePath("scenarios/README.md"));
  for (const std::string& key : PerturbationNames()) {
    for (const std::string& yaml : doc.YamlBlocks("perturbations." + key)) {
      // The example's perturbations on the default scenario.
      const Scenario s = Short(DefaultScenarioText() + yaml, {});
      test::RunOutcome r;
      ASSERT_NO_THROW(r = test::RunQuiet(s, "registry_perturbation_" + key)) << key << ":\n"
                                                                             << yaml;
      EXPECT_GE(r.iterations, 1) << key;
    }
  }
}

}  // namespace
}  // namespace pmvs
