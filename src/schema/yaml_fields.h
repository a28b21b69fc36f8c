// The strict reader of a Fields description (schema/fields.h): walks it over a YAML tree with
// strict_yaml's typed readers, so every key is known, typed and range-checked, and every error is
// the one-line InputError of io/strict_yaml.h naming the source, the key path and the line.
#pragma once
#include <yaml-cpp/yaml.h>

#include <functional>
#include <string>

#include "io/strict_yaml.h"
#include "schema/fields.h"

namespace pmvs {

// Resolves FieldVisitor::Path keys: (reader of the map, key, default) -> the value to store.
using PathResolver = std::function<std::string(strict_yaml::MapReader& map, const std::string& key,
                                               const std::string& fallback)>;

// Reads the map `node` (at key path `path`, "" for the root) with `body`, then rejects the keys
// body did not name. Paths are stored as written when `resolve` is empty.
void ReadYamlFields(const strict_yaml::Context& ctx, const YAML::Node& node,
                    const std::string& path, const FieldVisitor::Body& body,
                    const PathResolver& resolve = {});

}  // namespace pmvs
