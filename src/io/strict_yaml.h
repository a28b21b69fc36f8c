// Strict, typed reading of a YAML tree, for scenarios and campaigns alike. Every error is an
// InputError of one line, "<source>: <key.path>: <what was expected>, got <what was there>
// (line N)", where the source is the file, or the --set argument that put the value there (no
// line for a --set value, nor for a source in angle brackets such as "<dict>", which is no file).
#pragma once
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/error.h"
#include "io/value_range.h"

namespace pmvs::strict_yaml {

struct Context {
  std::string source;
  std::map<std::string, std::string> set_origin;  // key path -> the --set argument that set it
};

using pmvs::AnyFinite;
using pmvs::Fraction;
using pmvs::NonNegative;
using pmvs::Positive;
using pmvs::Range;

[[noreturn]] void Fail(const Context& ctx, const std::string& path, const YAML::Node& node,
                       const std::string& message);
// How a node reads in an error message: its scalar text, "a sequence", "a map" or "nothing".
std::string Describe(const YAML::Node& node);

double ReadDouble(const Context& ctx, const YAML::Node& node, const std::string& path,
                  const Range& range);
int ReadInt(const Context& ctx, const YAML::Node& node, const std::string& path, long long lo,
            long long hi);
bool ReadBool(const Context& ctx, const YAML::Node& node, const std::string& path);
std::string ReadString(const Context& ctx, const YAML::Node& node, const std::string& path);
// A sequence of exactly n numbers, or (when scalar_ok) one number repeated n times.
Eigen::VectorXd ReadVector(const Context& ctx, const YAML::Node& node, const std::string& path,
                           int n, const Range& range, bool scalar_ok = false);

// Reads one YAML map: each accessor marks its key as known, and Finish() rejects the rest. A
// missing key leaves the output at its default; a null map reads as an empty one.
class MapReader {
 public:
  MapReader(const Context& ctx, const YAML::Node& node, std::string path);

  bool Has(const std::string& key) const;
  // The child node (marked known); undefined when absent.
  YAML::Node Get(const std::string& key);
  std::string PathOf(const std::string& key) const;
  const Context& ctx() const { return ctx_; }

  void Double(const std::string& key, double* out, const Range& range);
  void Double(const std::string& key, std::optional<double>* out, const Range& range);
  void Int(const std::string& key, int* out, long long lo, long long hi);
  void Bool(const std::string& key, bool* out);
  void String(const std::string& key, std::string* out);
  void OneOf(const std::string& key, std::string* out, const std::vector<std::string>& allowed);
  void Vec3(const std::string& key, Eigen::Vector3d* out, const Range& range,
            bool scalar_ok = false);
  void Vec3(const std::string& key, std::optional<Eigen::Vector3d>* out, const Range& range,
            bool scalar_ok = false);
  // A list of names, each from `allowed`, non-empty and without repeats.
  void NameList(const std::string& key, std::vector<std::string>* out,
                const std::vector<std::string>& allowed);

  // Throws on the first key no accessor asked for.
  void Finish() const;

 private:
  const Context& ctx_;
  YAML::Node node_;
  std::string path_;
  std::set<std::string> known_;
};

// The elements of a sequence (a null node reads as empty); anything else is an error.
std::vector<YAML::Node> ReadSequence(const Context& ctx, const YAML::Node& node,
                                     const std::string& path);

// Parses YAML text; malformed YAML is an InputError "source:line:col: malformed YAML: ...".
YAML::Node LoadYamlText(const std::string& yaml_text, const std::string& source_name);

// The text of the file at path; InputError "path: <what> file not found" or "path: cannot read the
// <what> file".
std::string ReadYamlFile(const std::string& path, const std::string& what);

// Applies "key.path=value" overrides to the tree (strict_yaml_overrides.cc). The value is parsed as
// YAML, so "0.5", "[0, 0, 0.2]" and "{enabled: true}" all work. Missing maps on the way are
// created; a numeric component indexes a sequence. Records each path's --set in ctx->set_origin,
// so that later validation errors name the --set rather than the file.
void ApplyOverrides(YAML::Node& root, const std::vector<std::string>& sets, Context* ctx);

// parse(root, dir) on yaml_text, dir being source_name's folder ("." when it has none). A yaml-cpp
// exception that gets past the typed readers still becomes one InputError line naming the source.
template <class Parse>
auto ParseYamlDocument(const std::string& yaml_text, const std::string& source_name, Parse parse) {
  std::filesystem::path dir = std::filesystem::path(source_name).parent_path();
  if (dir.empty()) dir = ".";
  const YAML::Node root = LoadYamlText(yaml_text, source_name);
  try {
    return parse(root, dir);
  } catch (const YAML::Exception& e) {
    throw InputError(source_name + ": " + e.msg);
  }
}

}  // namespace pmvs::strict_yaml
