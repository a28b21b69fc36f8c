#include "control/law_variants.h"

#include <stdexcept>

#include "control/law_params.h"
#include "control/servo_law.h"
#include "schema/field_keys.h"

namespace pmvs {
namespace {

// The names of `key` in the law's block, and its default among them.
FieldKey VariantKey(const ServoLawInfo& law) {
  const std::unique_ptr<LawParams> params = law.make_params();
  if (params) {
    for (FieldKey& k : ListFieldKeys([&](FieldVisitor& v) { params->Describe(v); })) {
      if (k.path == law.variant_key && !k.choices.empty()) return k;
    }
  }
  throw std::logic_error("law_list.inc: " + law.name + "'s variants key '" + law.variant_key +
                         "' is no closed set of names in its block servo." + law.params_key);
}

std::vector<LawVariant> Build() {
  std::vector<LawVariant> out;
  for (const ServoLawInfo& law : ServoLawRegistry()) {
    out.push_back({law.name, law.name, {"servo.law=" + law.name}, law.description});
    if (law.variant_key.empty()) continue;
    const FieldKey key = VariantKey(law);
    out.back().description += " (" + law.variant_key + " " + key.value + ")";
    for (const std::string& name : key.choices) {
      if (name == key.value) continue;
      out.push_back({law.name + "_" + name,
                     law.name,
                     {"servo.law=" + law.name,
                      "servo." + law.params_key + "." + law.variant_key + "=" + name},
                     law.description + " (" + law.variant_key + " " + name + ")"});
    }
  }
  for (std::size_t i = 0; i < out.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (out[i].name == out[j].name) {
        throw std::logic_error("law_list.inc: the law variant " + out[i].name + " is named twice");
      }
    }
  }
  return out;
}

}  // namespace

const std::vector<LawVariant>& LawVariants() {
  static const std::vector<LawVariant> variants = Build();
  return variants;
}

const LawVariant* FindLawVariant(const std::string& name) {
  for (const LawVariant& v : LawVariants()) {
    if (v.name == name) return &v;
  }
  return nullptr;
}

}  // namespace pmvs
