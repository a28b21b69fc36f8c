// Laws registered at run time (src/control/servo_law.h, RegisterRuntimeLaw; the Python module's
// pmvs.register_law): the scenario parser's servo.law check, MakeServoLaw and the list of names
// see them beside law_list.inc's, and only while they are registered.
#include <algorithm>

#include <gtest/gtest.h>

#include "control/moment_feature_law.h"
#include "control/servo_law.h"
#include "core/error.h"
#include "scenario/scenario.h"

namespace pmvs {
namespace {

// A law that commands a constant twist: enough to tell it from every built-in law.
class ConstantLaw : public ServoLaw {
 public:
  explicit ConstantLaw(double vx) : vx_(vx) {}
  void Teach(const GrayImage&, const Intrinsics&, const TaughtDepth&) override {}
  ServoCommand Step(const ServoFrame&) override {
    ServoCommand c;
    c.v(0) = vx_;
    return c;
  }
  std::vector<std::string> FeatureNames() const override { return {"x"}; }

 private:
  double vx_;
};

std::unique_ptr<ServoLaw> MakeConstant(const ServoConfig& c) {
  return std::make_unique<ConstantLaw>(c.law_params.Get<MomentParams>().gain);
}

bool Has(const std::vector<std::string>& names, const std::string& n) {
  return std::find(names.begin(), names.end(), n) != names.end();
}

TEST(RuntimeLaws, ARegisteredLawParsesRunsAndGoesAway) {
  EXPECT_THROW(LoadDefaultScenario({"servo.law=constant_test"}), InputError);
  RegisterRuntimeLaw("constant_test", &MakeConstant);
  EXPECT_TRUE(IsRuntimeLaw("constant_test"));
  EXPECT_FALSE(IsRuntimeLaw("moments"));
  const std::vector<std::string> names = ServoLawNames();
  EXPECT_TRUE(Has(names, "constant_test"));
  EXPECT_EQ(names.front(), ServoLawRegistry().front().name);  // built-in first
  const Scenario s = LoadDefaultScenario({"servo.law=constant_test", "servo.moments.gain=0.25"});
  std::unique_ptr<ServoLaw> law = MakeServoLaw(s.servo);
  ASSERT_TRUE(law);
  EXPECT_EQ(law->Step(ServoFrame{}).v(0), 0.25);
  EXPECT_EQ(law->FeatureNames(), std::vector<std::string>{"x"});

  EXPECT_TRUE(UnregisterRuntimeLaw("constant_test"));
  EXPECT_FALSE(UnregisterRuntimeLaw("constant_test"));
  EXPECT_FALSE(Has(ServoLawNames(), "constant_test"));
  try {
    LoadDefaultScenario({"servo.law=constant_test"});
    FAIL() << "an unregistered law parsed";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("servo.law"), std::string::npos) << e.what();
  }
  EXPECT_THROW(MakeServoLaw(s.servo), InputError);
}

TEST(RuntimeLaws, BuiltInNamesAndNonNamesAreRefused) {
  EXPECT_THROW(RegisterRuntimeLaw("moments", &MakeConstant), InputError);
  EXPECT_THROW(RegisterRuntimeLaw("two words", &MakeConstant), InputError);
  EXPECT_THROW(RegisterRuntimeLaw("9lives", &MakeConstant), InputError);
  EXPECT_THROW(RegisterRuntimeLaw("", &MakeConstant), InputError);
  EXPECT_THROW(RegisterRuntimeLaw("no_factory", RuntimeLawFactory()), InputError);
  EXPECT_FALSE(IsRuntimeLaw("no_factory"));
}

TEST(RuntimeLaws, RegisteringANameAgainReplacesTheLaw) {
  RegisterRuntimeLaw("replaced_test", &MakeConstant);
  RegisterRuntimeLaw("replaced_test", [](const ServoConfig&) -> std::unique_ptr<ServoLaw> {
    return std::make_unique<ConstantLaw>(-1);
  });
  int count = 0;
  for (const std::string& n : ServoLawNames()) count += n == "replaced_test";
  EXPECT_EQ(count, 1);
  const Scenario s = LoadDefaultScenario({"servo.law=replaced_test"});
  EXPECT_EQ(MakeServoLaw(s.servo)->Step(ServoFrame{}).v(0), -1);
  UnregisterRuntimeLaw("replaced_test");
}

}  // namespace
}  // namespace pmvs
