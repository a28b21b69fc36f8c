#include "control/servo_law.h"
#include "core/error.h"

namespace pmvs {

#define PMVS_LAW(name, factory, params_key, params, description) \
  std::unique_ptr<ServoLaw> factory(const ServoConfig& config);  \
  std::unique_ptr<LawParams> params();
#include "control/law_list.inc"
#undef PMVS_LAW

const char* LawStatusName(LawStatus s) {
  switch (s) {
    case LawStatus::kOk:
      return "ok";
    case LawStatus::kTargetLost:
      return "target_lost";
    case LawStatus::kSingular:
      return "singular";
    case LawStatus::kNonFinite:
      return "non_finite";
  }
  return "unknown";
}

std::unique_ptr<LawParams> NoLawParams() { return nullptr; }

const std::vector<ServoLawInfo>& ServoLawRegistry() {
  static const std::vector<ServoLawInfo> registry = {
#define PMVS_LAW(name, factory, params_key, params, description) \
  {#name, &factory, params_key, &params, description},
#include "control/law_list.inc"
#undef PMVS_LAW
  };
  return registry;
}

std::unique_ptr<ServoLaw> MakeServoLaw(const ServoConfig& config) {
  std::string known;
  for (const ServoLawInfo& law : ServoLawRegistry()) {
    if (law.name == config.law) return law.make(config);
    known += (known.empty() ? "" : ", ") + law.name;
  }
  throw InputError("servo.law: unknown law '" + config.law + "' (registered: " + known + ")");
}

}  // namespace pmvs
