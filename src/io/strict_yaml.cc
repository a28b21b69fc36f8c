#include "io/strict_yaml.h"

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <vector>

#include "core/error.h"

namespace pmvs::strict_yaml {
namespace {

bool StartsWith(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

// The --set argument that put the value at `path` there, if any.
const std::string* SetOrigin(const Context& ctx, const std::string& path) {
  for (const auto& [key, arg] : ctx.set_origin) {
    if (path == key || StartsWith(path, key + ".") || StartsWith(path, key + "[")) return &arg;
  }
  return nullptr;
}

// Quoted scalars are strings in YAML; a number or a bool must be written plain.
bool IsPlainScalar(const YAML::Node& node) { return node.IsScalar() && node.Tag() != "!"; }

std::optional<double> ParseNumber(const std::string& text) {
  static const char* kInf[] = {".inf", ".Inf", ".INF", "+.inf", "+.Inf", "+.INF"};
  static const char* kNegInf[] = {"-.inf", "-.Inf", "-.INF"};
  static const char* kNan[] = {".nan", ".NaN", ".NAN"};
  for (const char* s : kInf) {
    if (text == s) return std::numeric_limits<double>::infinity();
  }
  for (const char* s : kNegInf) {
    if (text == s) return -std::numeric_limits<double>::infinity();
  }
  for (const char* s : kNan) {
    if (text == s) return std::numeric_limits<double>::quiet_NaN();
  }
  if (text.empty()) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size()) return std::nullopt;
  return v;
}

bool InRange(double v, const Range& r) {
  if (!std::isfinite(v)) return false;
  if (r.lo_open ? !(v > r.lo) : !(v >= r.lo)) return false;
  if (r.hi_open ? !(v < r.hi) : !(v <= r.hi)) return false;
  return true;
}

std::string IntWords(long long lo, long long hi) {
  if (hi >= INT_MAX) {
    if (lo == 1) return "must be a positive integer";
    if (lo == 0) return "must be a non-negative integer";
    return "must be an integer >= " + std::to_string(lo);
  }
  return "must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
}

}  // namespace

void Fail(const Context& ctx, const std::string& path, const YAML::Node& node,
          const std::string& message) {
  const std::string* origin = SetOrigin(ctx, path);
  std::string out = origin ? "--set " + *origin : ctx.source;
  if (!path.empty()) out += ": " + path;
  out += ": " + message;
  // Line numbers of values that came from --set would point into the argument, not the file; a
  // source in angle brackets ("<dict>": a Python dict, docs/python.md) is no file the user has,
  // so its errors name the key path only.
  const bool file = ctx.source.empty() || ctx.source.front() != '<';
  if (!origin && file && node.IsDefined() && !node.Mark().is_null()) {
    out += " (line " + std::to_string(node.Mark().line + 1) + ")";
  }
  throw InputError(out);
}

std::string Describe(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing";
  if (node.IsSequence()) return "a sequence";
  if (node.IsMap()) return "a map";
  if (node.Tag() == "!") return "the string \"" + node.Scalar() + "\"";
  return node.Scalar();
}

double ReadDouble(const Context& ctx, const YAML::Node& node, const std::string& path,
                  const Range& range) {
  std::optional<double> v;
  if (IsPlainScalar(node)) v = ParseNumber(node.Scalar());
  if (!v || !InRange(*v, range))
    Fail(ctx, path, node, std::string(range.words) + ", got " + Describe(node));
  return *v;
}

int ReadInt(const Context& ctx, const YAML::Node& node, const std::string& path, long long lo,
            long long hi) {
  bool ok = false;
  long long v = 0;
  if (IsPlainScalar(node) && !node.Scalar().empty()) {
    const std::string& text = node.Scalar();
    char* end = nullptr;
    errno = 0;
    v = std::strtoll(text.c_str(), &end, 10);
    ok = errno == 0 && end == text.c_str() + text.size() && v >= lo && v <= hi;
  }
  if (!ok) Fail(ctx, path, node, IntWords(lo, hi) + ", got " + Describe(node));
  return static_cast<int>(v);
}

bool ReadBool(const Context& ctx, const YAML::Node& node, const std::string& path) {
  if (IsPlainScalar(node)) {
    std::string t = node.Scalar();
    std::transform(t.begin(), t.end(), t.begin(), [](unsigned char c) { return std::tolower(c); });
    if (t == "true") return true;
    if (t == "false") return false;
  }
  Fail(ctx, path, node, "must be true or false, got " + Describe(node));
}

std::string ReadString(const Context& ctx, const YAML::Node& node, const std::string& path) {
  if (!node.IsScalar()) Fail(ctx, path, node, "must be a string, got " + Describe(node));
  return node.Scalar();
}

Eigen::VectorXd ReadVector(const Context& ctx, const YAML::Node& node, const std::string& path,
                           int n, const Range& range, bool scalar_ok) {
  if (scalar_ok && node.IsScalar()) {
    return Eigen::VectorXd::Constant(n, ReadDouble(ctx, node, path, range));
  }
  std::string words = "must be a sequence of " + std::to_string(n) + " numbers" +
                      (scalar_ok ? " or one number" : "");
  if (!node.IsSequence()) Fail(ctx, path, node, words + ", got " + Describe(node));
  if (static_cast<int>(node.size()) != n) {
    Fail(ctx, path, node, words + ", got " + std::to_string(node.size()));
  }
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) {
    v[i] = ReadDouble(ctx, node[i], path + "[" + std::to_string(i) + "]", range);
  }
  return v;
}

std::vector<YAML::Node> ReadSequence(const Context& ctx, const YAML::Node& node,
                                     const std::string& path) {
  std::vector<YAML::Node> out;
  if (!node.IsDefined() || node.IsNull()) return out;
  if (!node.IsSequence()) Fail(ctx, path, node, "must be a sequence, got " + Describe(node));
  for (std::size_t i = 0; i < node.size(); ++i) out.push_back(node[i]);
  return out;
}

MapReader::MapReader(const Context& ctx, const YAML::Node& node, std::string path)
    : ctx_(ctx),
      // A missing key comes as an invalid node, which yaml-cpp lets us neither query nor
      // assign to: stand in an empty map for it (and for an explicit null).
      node_(node.IsDefined() && !node.IsNull() ? node : YAML::Node(YAML::NodeType::Map)),
      path_(std::move(path)) {
  if (!node_.IsMap()) Fail(ctx_, path_, node_, "must be a map, got " + Describe(node_));
  // yaml-cpp keeps repeated keys and reads the first: say so rather than drop one silently.
  std::set<std::string> seen;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string key = it->first.Scalar();
    if (!seen.insert(key).second) Fail(ctx_, PathOf(key), it->first, "repeated key");
  }
}

bool MapReader::Has(const std::string& key) const {
  const YAML::Node& n = node_;
  return n[key].IsDefined();
}

YAML::Node MapReader::Get(const std::string& key) {
  known_.insert(key);
  const YAML::Node& n = node_;
  return n[key];
}

std::string MapReader::PathOf(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

void MapReader::Double(const std::string& key, double* out, const Range& range) {
  YAML::Node n = Get(key);
  if (n.IsDefined()) *out = ReadDouble(ctx_, n, PathOf(key), range);
}

void MapReader::Double(const std::string& key, std::optional<double>* out, const Range& range) {
  YAML::Node n = Get(key);
  if (n.IsDefined()) *out = ReadDouble(ctx_, n, PathOf(key), range);
}

void MapReader::Int(const std::string& key, int* out, long long lo, long long hi) {
  YAML::Node n = Get(key);
  if (n.IsDefined()) *out = ReadInt(ctx_, n, PathOf(key), lo, hi);
}

void MapReader::Bool(const std::string& key, bool* out) {
  YAML::Node n = Get(key);
  if (n.IsDefined()) *out = ReadBool(ctx_, n, PathOf(key));
}

void MapReader::String(const std::string& key, std::string* out) {
  YAML::Node n = Get(key);
  if (n.IsDefined()) *out = ReadString(ctx_, n, PathOf(key));
}

void MapReader::OneOf(const std::string& key, std::string* out,
                      const std::vector<std::string>& allowed) {
  YAML::Node n = Get(key);
  if (!n.IsDefined()) return;
  std::string words = "must be one of";
  for (std::size_t i = 0; i < allowed.size(); ++i) {
    words += (i ? ", \"" : " \"") + allowed[i] + "\"";
  }
  if (n.IsScalar() && std::find(allowed.begin(), allowed.end(), n.Scalar()) != allowed.end()) {
    *out = n.Scalar();
    return;
  }
  Fail(ctx_, PathOf(key), n, words + ", got " + Describe(n));
}

void MapReader::Vec3(const std::string& key, Eigen::Vector3d* out, const Range& range,
                     bool scalar_ok) {
  YAML::Node n = Get(key);
  if (n.IsDefined()) *out = ReadVector(ctx_, n, PathOf(key), 3, range, scalar_ok);
}

void MapReader::Vec3(const std::string& key, std::optional<Eigen::Vector3d>* out,
                     const Range& range, bool scalar_ok) {
  YAML::Node n = Get(key);
  if (n.IsDefined()) *out = Eigen::Vector3d(ReadVector(ctx_, n, PathOf(key), 3, range, scalar_ok));
}

void MapReader::NameList(const std::string& key, std::vector<std::string>* out,
                         const std::vector<std::string>& allowed) {
  YAML::Node n = Get(key);
  if (!n.IsDefined()) return;
  const std::string path = PathOf(key);
  if (!n.IsSequence() || n.size() == 0) {
    Fail(ctx_, path, n, "must be a non-empty sequence of names, got " + Describe(n));
  }
  std::vector<std::string> names;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string item_path = path + "[" + std::to_string(i) + "]";
    const YAML::Node item = n[i];
    std::string name = item.IsScalar() ? item.Scalar() : std::string();
    if (std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
      std::string words = "must be one of";
      for (std::size_t k = 0; k < allowed.size(); ++k) words += (k ? ", " : " ") + allowed[k];
      Fail(ctx_, item_path, item, words + ", got " + Describe(item));
    }
    if (std::find(names.begin(), names.end(), name) != names.end()) {
      Fail(ctx_, item_path, item, "repeats \"" + name + "\"");
    }
    names.push_back(name);
  }
  *out = names;
}

void MapReader::Finish() const {
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string key = it->first.Scalar();
    if (known_.count(key)) continue;
    std::string words = "unknown key; known keys here:";
    for (const auto& k : known_) words += " " + k;
    Fail(ctx_, PathOf(key), it->first, words);
  }
}

YAML::Node LoadYamlText(const std::string& yaml_text, const std::string& source_name) {
  try {
    // One document: a second one (after "---") would otherwise be dropped unread, with whatever
    // it sets or misspells.
    std::vector<YAML::Node> docs = YAML::LoadAll(yaml_text);
    if (docs.size() > 1) {
      const int line = docs[1].Mark().line;  // -1 for an empty document
      throw InputError(source_name + (line >= 0 ? ":" + std::to_string(line + 1) : "") +
                       ": a second YAML document; a scenario or campaign file holds one (remove "
                       "the \"---\" line before it)");
    }
    return docs.empty() ? YAML::Node() : docs[0];
  } catch (const YAML::ParserException& e) {
    throw InputError(source_name + ":" + std::to_string(e.mark.line + 1) + ":" +
                     std::to_string(e.mark.column + 1) + ": malformed YAML: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw InputError(source_name + ": malformed YAML: " + e.msg);
  }
}

std::string ReadYamlFile(const std::string& path, const std::string& what) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(path + ": " + what + " file not found");
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  if (in.is_open()) text << in.rdbuf();
  if (!in.is_open() || in.bad()) throw InputError(path + ": cannot read the " + what + " file");
  return text.str();
}

}  // namespace pmvs::strict_yaml
