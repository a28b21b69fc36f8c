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
  // A closed set of names (FieldVisitor::OneOf and Enum, not their optional forms): the names,
  // and the one the walked struct holds (its default, for a default-constructed struct); empty
  // otherwise.
  std::vector<std::string> choices;
  std::string value;
};

// Walks body on scratch values (optional maps present, lists of one item), so pass it a
// default-constructed struct.
std::vector<FieldKey> ListFieldKeys(const FieldVisitor::Body& body);

}  // namespace pmvs
