// Pieces of the scenario parser shared between its files; not for use outside src/scenario.
#pragma once
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "scenario/scenario.h"
#include "scenario/scenario_yaml.h"

namespace pmvs::scenario_internal {

// Applies "key.path=value" overrides to the tree (scenario_overrides.cc). The value is parsed as
// YAML, so "0.5", "[0, 0, 0.2]" and "{enabled: true}" all work. Missing maps on the way are
// created; a numeric component indexes a sequence. Records each path's --set in ctx->set_origin,
// so that later validation errors name the --set rather than the file.
void ApplyOverrides(YAML::Node& root, const std::vector<std::string>& sets,
                    scenario_yaml::Context* ctx);

// The `perturbations` map (scenario_parse_perturbations.cc).
Perturbations ParsePerturbations(const scenario_yaml::Context& ctx, const YAML::Node& node,
                                 const std::string& path);

}  // namespace pmvs::scenario_internal
