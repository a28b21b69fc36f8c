// Laws registered at run time (control/servo_law.h): a list beside the static one of
// law_list.inc, behind a mutex: a Python thread may register a law while a run, which released
// the GIL, looks one up.
#include <algorithm>
#include <cctype>
#include <mutex>

#include "control/servo_law.h"
#include "core/error.h"

namespace pmvs {
namespace {

struct RuntimeLaw {
  std::string name;
  RuntimeLawFactory make;
};

std::mutex& Mutex() {
  static std::mutex m;
  return m;
}

std::vector<RuntimeLaw>& Laws() {
  static std::vector<RuntimeLaw> laws;
  return laws;
}

bool IsName(const std::string& s) {
  if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0]))) return false;
  return std::all_of(s.begin(), s.end(),
                     [](unsigned char c) { return std::isalnum(c) || c == '_'; });
}

}  // namespace

void RegisterRuntimeLaw(const std::string& name, RuntimeLawFactory make) {
  if (!IsName(name)) {
    throw InputError("register_law: '" + name +
                     "' is not a law name (letters, digits and '_', not starting with a digit)");
  }
  for (const ServoLawInfo& law : ServoLawRegistry()) {
    if (law.name == name) throw InputError("register_law: '" + name + "' is a built-in law");
  }
  if (!make) throw InputError("register_law: '" + name + "' needs a factory");
  std::lock_guard<std::mutex> lock(Mutex());
  for (RuntimeLaw& law : Laws()) {
    if (law.name == name) {
      law = {name, std::move(make)};
      return;
    }
  }
  Laws().push_back({name, std::move(make)});
}

bool UnregisterRuntimeLaw(const std::string& name) {
  std::lock_guard<std::mutex> lock(Mutex());
  auto& laws = Laws();
  const auto it = std::find_if(laws.begin(), laws.end(),
                               [&](const RuntimeLaw& l) { return l.name == name; });
  if (it == laws.end()) return false;
  laws.erase(it);
  return true;
}

bool IsRuntimeLaw(const std::string& name) {
  std::lock_guard<std::mutex> lock(Mutex());
  for (const RuntimeLaw& law : Laws()) {
    if (law.name == name) return true;
  }
  return false;
}

std::vector<std::string> ServoLawNames() {
  std::vector<std::string> names;
  for (const ServoLawInfo& law : ServoLawRegistry()) names.push_back(law.name);
  std::lock_guard<std::mutex> lock(Mutex());
  for (const RuntimeLaw& law : Laws()) names.push_back(law.name);
  return names;
}

// The runtime half of MakeServoLaw (registry.cc): nullptr when no runtime law has that name.
std::unique_ptr<ServoLaw> MakeRuntimeLaw(const ServoConfig& config) {
  RuntimeLawFactory make;
  {
    std::lock_guard<std::mutex> lock(Mutex());
    for (const RuntimeLaw& law : Laws()) {
      if (law.name == config.law) make = law.make;
    }
  }
  return make ? make(config) : nullptr;  // called unlocked: the factory may run Python code
}

}  // namespace pmvs
