// Pieces of the scenario parser shared between its files; not for use outside src/scenario.
#pragma once
#include <string>

namespace pmvs::scenario_internal {

// A run name: letters, digits, '_', '-' and '.', not "." or "..".
bool IsValidName(const std::string& name);

}  // namespace pmvs::scenario_internal
