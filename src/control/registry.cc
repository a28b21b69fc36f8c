#include "control/servo_law.h"
#include "core/error.h"

namespace pmvs {

#define PMVS_LAW(name, factory, params_key, params, variants, description) \
  std::unique_ptr<ServoLaw> factory(const ServoConfig& config);  \
  std::unique_ptr<LawParams> params();
#include "control/law_list.inc"
#undef PMVS_LAW
std::unique_ptr<ServoLaw> MakeRuntimeLaw(const ServoConfig& config);  // runtime_laws.cc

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
    case LawStatus::kError:
      return "error";
  }
  return "unknown";
}

std::unique_ptr<LawParams> NoLawParams() { return nullptr; }

const std::vector<ServoLawInfo>& ServoLawRegistry() {
  static const std::vector<ServoLawInfo> registry = {
#define PMVS_LAW(name, factory, params_key, params, variants, description) \
  {#name, &factory, params_key, &params, variants, description},
#include "control/law_list.inc"
#undef PMVS_LAW
  };
  return registry;
}

std::unique_ptr<ServoLaw> MakeServoLaw(const ServoConfig& config) {
  for (const ServoLawInfo& law : ServoLawRegistry()) {
    if (law.name == config.law) return law.make(config);
  }
  if (std::unique_ptr<ServoLaw> law = MakeRuntimeLaw(config)) return law;
  std::string known;
  for (const std::string& name : ServoLawNames()) known += (known.empty() ? "" : ", ") + name;
  throw InputError("servo.law: unknown law '" + config.law + "' (registered: " + known + ")");
}

}  // namespace pmvs
