// --set key.path=value (scenarios and campaigns alike): edits the YAML tree before validation, so
// an override is checked exactly like the file's own value and can reach any key, including ones
// the file leaves out.
#include <string>
#include <vector>

#include "core/error.h"
#include "io/strict_yaml.h"

namespace pmvs::strict_yaml {
namespace {

std::vector<std::string> SplitPath(const std::string& path) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    std::size_t dot = path.find('.', start);
    parts.push_back(path.substr(start, dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return parts;
}

// At most 9 digits: every index that fits a sequence, and none that overflows std::stoul.
bool IsIndex(const std::string& s) {
  return !s.empty() && s.size() <= 9 && s.find_first_not_of("0123456789") == std::string::npos;
}

[[noreturn]] void Bad(const std::string& arg, const std::string& why) {
  throw InputError("--set " + arg + ": " + why);
}

// Walks down one component per call. Recursion (rather than reassigning one YAML::Node variable)
// matters: assigning a yaml-cpp Node that refers into a tree overwrites the tree.
void SetAt(YAML::Node node, const std::vector<std::string>& parts, std::size_t i,
           const YAML::Node& value, const std::string& arg, std::string* path) {
  const std::string& part = parts[i];
  const bool last = i + 1 == parts.size();
  if (node.IsSequence()) {
    if (!IsIndex(part) || std::stoul(part) >= node.size()) {
      Bad(arg, *path + " is a sequence of " + std::to_string(node.size()) + " items; \"" + part +
                   "\" is not an index into it");
    }
    std::size_t k = std::stoul(part);
    *path += "[" + part + "]";
    if (last) {
      node[k] = value;
      return;
    }
    SetAt(node[k], parts, i + 1, value, arg, path);
    return;
  }
  if (!node.IsMap()) {
    Bad(arg, *path + " is a single value, so it has no key \"" + part + "\"");
  }
  *path += (path->empty() ? "" : ".") + part;
  if (last) {
    node[part] = value;
    return;
  }
  YAML::Node child = node[part];
  if (!child.IsDefined() || child.IsNull()) {
    node[part] = YAML::Node(YAML::NodeType::Map);
  }
  SetAt(node[part], parts, i + 1, value, arg, path);
}

}  // namespace

void ApplyOverrides(YAML::Node& root, const std::vector<std::string>& sets, Context* ctx) {
  for (const std::string& arg : sets) {
    const std::size_t eq = arg.find('=');
    if (eq == std::string::npos) Bad(arg, "expected key.path=value");
    const std::string key = arg.substr(0, eq);
    const std::string text = arg.substr(eq + 1);
    std::vector<std::string> parts = SplitPath(key);
    for (const auto& p : parts) {
      if (p.empty()) Bad(arg, "the key path \"" + key + "\" has an empty component");
    }
    YAML::Node value;
    try {
      value = YAML::Load(text);
    } catch (const YAML::Exception& e) {
      Bad(arg, "the value is not valid YAML: " + e.msg);
    }
    if (!value.IsDefined() || value.IsNull()) Bad(arg, "needs a value after '='");
    std::string path;
    SetAt(root, parts, 0, value, arg, &path);
    ctx->set_origin[path] = arg;
  }
}

}  // namespace pmvs::strict_yaml
