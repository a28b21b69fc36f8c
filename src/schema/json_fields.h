// A Fields description (schema/fields.h) to and from JSON. The writer gives every key (unset
// optional values left out, lists as arrays); the reader takes such JSON back (our own output:
// absent and null keys keep their defaults, and nothing is range-checked again).
#pragma once
#include <nlohmann/json.hpp>

#include "schema/fields.h"

namespace pmvs {

nlohmann::json WriteJsonFields(const FieldVisitor::Body& body);
// Throws nlohmann::json::exception when a value has the wrong JSON type.
void ReadJsonFields(const nlohmann::json& j, const FieldVisitor::Body& body);

}  // namespace pmvs
