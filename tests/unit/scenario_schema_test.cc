// The scenario schema (Fields, docs/schema.md) as the parser, ToJson and the documentation see it:
// every key, found by walking the description (so a key added later is covered without editing
// this test), round-trips through ToYaml and the parser with a non-default value, and is
// documented in scenarios/README.md.
#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "nondefault_fields.h"
#include "scenario/scenario.h"
#include "schema/field_keys.h"
#include "schema_support.h"
#include "test_support.h"

namespace pmvs {
namespace {

using nlohmann::json;

// A file other than `current` that exists, for the keys that name files.
std::string OtherFile(const std::string& key, const std::string& current) {
  const std::string a = test::SourcePath("scenarios/README.md");
  return current == a ? test::SourcePath("README.md") : a;
}

// Every key of a scenario, each with a value other than its default.
Scenario NonDefaultScenario() {
  Scenario s = ParseScenario("", "x.yaml");
  test::NonDefaultFiller filler(OtherFile);
  Fields(filler, s);
  return s;
}

std::vector<FieldKey> ScenarioKeys() {
  Scenario scratch;
  return ListFieldKeys([&](FieldVisitor& v) { Fields(v, scratch); });
}

TEST(ScenarioSchema, EveryKeyRoundTripsWithANonDefaultValue) {
  const Scenario s = NonDefaultScenario();
  const json defaults = ToJson(ParseScenario("", "x.yaml"));
  const json filled = ToJson(s);
  std::string yaml = ToYaml(s);
  Scenario back;
  ASSERT_NO_THROW(back = ParseScenario(yaml, "roundtrip.yaml")) << yaml;
  EXPECT_EQ(ToJson(back), filled) << yaml;
  const std::vector<FieldKey> keys = ScenarioKeys();
  EXPECT_GT(keys.size(), 80u);
  for (const FieldKey& k : keys) {
    const json::json_pointer at(test::JsonPointer(k.path));
    ASSERT_TRUE(filled.contains(at)) << k.path << " is not in ToJson";
    if (k.kind != FieldKey::Kind::kValue) continue;
    // servo.dom.preset sets the schedule: the filler's preset (pmvs) makes it rational, and the
    // filler then moves it on to the one other value, the default preset's exponential.
    if (k.path == "servo.dom.order_schedule") continue;
    EXPECT_TRUE(!defaults.contains(at) || defaults.at(at) != filled.at(at))
        << k.path << " kept its default " << filled.at(at);
  }
}

TEST(ScenarioSchema, EveryKeyIsInTheReadme) {
  const test::DocSections doc(test::SourcePath("scenarios/README.md"));
  for (const FieldKey& k : ScenarioKeys()) {
    EXPECT_TRUE(doc.Documents(k.path)) << k.path << " is not documented in scenarios/README.md";
  }
}

// The check itself: a key the README does not have is reported.
TEST(ScenarioSchema, TheReadmeCheckFindsAMissingKey) {
  const test::DocSections doc(test::SourcePath("scenarios/README.md"));
  EXPECT_TRUE(doc.Documents("servo.luminance.gain"));
  EXPECT_TRUE(doc.Documents("perturbations.occluders[].path[].t_s"));
  EXPECT_FALSE(doc.Documents("servo.luminance.colour"));
  EXPECT_FALSE(doc.Documents("perturbations.sensor.wind"));
  EXPECT_FALSE(doc.Documents("weather.rain"));
}

}  // namespace
}  // namespace pmvs
