#include "control/law_params.h"

#include "control/servo_law.h"
#include "schema/fields.h"

namespace pmvs {

LawParamsSet::LawParamsSet() {
  for (const ServoLawInfo& law : ServoLawRegistry()) {
    if (std::unique_ptr<LawParams> p = law.make_params()) {
      blocks_.push_back({law.params_key, std::move(p)});
    }
  }
}

LawParamsSet::LawParamsSet(const LawParamsSet& other) { *this = other; }

LawParamsSet& LawParamsSet::operator=(const LawParamsSet& other) {
  if (this == &other) return *this;
  blocks_.clear();
  for (const Block& b : other.blocks_) blocks_.push_back({b.key, b.params->Clone()});
  return *this;
}

void LawParamsSet::Describe(FieldVisitor& v) {
  for (Block& b : blocks_) {
    v.Map(b.key, [&](FieldVisitor& sub) { b.params->Describe(sub); });
  }
}

}  // namespace pmvs
