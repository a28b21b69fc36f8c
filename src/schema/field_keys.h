// The keys a Fields description (schema/fields.h) names, as dotted paths: "servo.tolerance",
// "servo.adaptive_gain.enabled"; a list's items add "[]": "perturbations.lighting[].start_s".
// The documentation test checks each against scenarios/README.md.
#pragma once
#include <string>
#include <vector>

#include "schema/fields.h"

namespace pmvs {

struct FieldKey {
  enum class Kind { kValue, kMap, kList };
  std::string path;
  Kind kind;
};

// Walks body on scratch values (optional maps present, lists of one item), so pass it a
// default-constructed struct.
std::vector<FieldKey> ListFieldKeys(const FieldVisitor::Body& body);

}  // namespace pmvs
