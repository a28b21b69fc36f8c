#include "schema/yaml_fields.h"

#include <algorithm>
#include <optional>
#include <utility>

namespace pmvs {
namespace {

using strict_yaml::Context;
using strict_yaml::Fail;
using strict_yaml::MapReader;

class YamlReader final : public FieldVisitor {
 public:
  YamlReader(const Context& ctx, YAML::Node node, std::string path, const PathResolver& resolve)
      : ctx_(ctx), node_(std::move(node)), path_(std::move(path)), resolve_(resolve) {}

  // The keys nobody asked for are errors (only when the node was read as a map).
  void Finish() const {
    if (map_) map_->Finish();
  }

  void Double(const std::string& key, double& v, const Range& range) override {
    if (key.empty()) {
      v = strict_yaml::ReadDouble(ctx_, node_, path_, range);
    } else {
      map().Double(key, &v, range);
    }
  }
  void Double(const std::string& key, std::optional<double>& v, const Range& range) override {
    map().Double(key, &v, range);
  }
  void Integer(const std::string& key, long long& v, long long lo, long long hi) override {
    const YAML::Node n = Node(key);
    if (n.IsDefined()) v = strict_yaml::ReadInt(ctx_, n, PathOf(key), lo, hi);
  }
  void Integer(const std::string& key, std::optional<long long>& v, long long lo,
               long long hi) override {
    const YAML::Node n = Node(key);
    if (n.IsDefined()) v = strict_yaml::ReadInt(ctx_, n, PathOf(key), lo, hi);
  }
  void Bool(const std::string& key, bool& v) override {
    const YAML::Node n = Node(key);
    if (n.IsDefined()) v = strict_yaml::ReadBool(ctx_, n, PathOf(key));
  }
  void String(const std::string& key, std::string& v, const TextCheck& check) override {
    const YAML::Node n = Node(key);
    if (!n.IsDefined()) return;
    v = strict_yaml::ReadString(ctx_, n, PathOf(key));
    if (!check) return;
    const std::string why = check(v);
    if (!why.empty()) Fail(ctx_, PathOf(key), n, why);
  }
  void OneOf(const std::string& key, std::string& v,
             const std::vector<std::string>& allowed) override {
    if (!key.empty()) return map().OneOf(key, &v, allowed);
    // An item of a list: the same check as MapReader::OneOf, on this node.
    if (node_.IsScalar() &&
        std::find(allowed.begin(), allowed.end(), node_.Scalar()) != allowed.end()) {
      v = node_.Scalar();
      return;
    }
    std::string words = "must be one of";
    for (std::size_t i = 0; i < allowed.size(); ++i)
      words += (i ? ", \"" : " \"") + allowed[i] + "\"";
    Fail(ctx_, path_, node_, words + ", got " + strict_yaml::Describe(node_));
  }
  void OneOf(const std::string& key, std::optional<std::string>& v,
             const std::vector<std::string>& allowed) override {
    if (!map().Has(key)) {
      map().Get(key);  // a known key even when absent
      return;
    }
    std::string t = v.value_or("");
    map().OneOf(key, &t, allowed);
    v = t;
  }
  void NameList(const std::string& key, std::vector<std::string>& v,
                const std::vector<std::string>& allowed) override {
    map().NameList(key, &v, allowed);
  }
  void Path(const std::string& key, std::string& v) override {
    if (resolve_) {
      v = resolve_(map(), key, v);
    } else {
      String(key, v, {});
    }
  }
  void Numbers(const std::string& key, double* v, int n, const Range& range,
               bool scalar_ok) override {
    const YAML::Node node = Node(key);
    if (!node.IsDefined()) return;
    const Eigen::VectorXd x = strict_yaml::ReadVector(ctx_, node, PathOf(key), n, range, scalar_ok);
    for (int i = 0; i < n; ++i) v[i] = x[i];
  }
  void OptionalNumbers(const std::string& key, bool& present, double* v, int n, const Range& range,
                       bool scalar_ok) override {
    if (!map().Has(key)) {
      map().Get(key);  // a known key even when absent
      return;
    }
    present = true;
    Numbers(key, v, n, range, scalar_ok);
  }
  void Map(const std::string& key, const Body& body) override {
    ReadYamlFields(ctx_, Node(key), PathOf(key), body, resolve_);
  }
  void OptionalMap(const std::string& key, bool& present, const Body& body) override {
    if (!map().Has(key)) {
      map().Get(key);
      return;
    }
    present = true;
    Map(key, body);
  }
  void List(const std::string& key, const ListRule& rule, std::size_t,
            const std::function<void()>& clear, const Item& item) override {
    const YAML::Node n = Node(key);
    const std::string path = PathOf(key);
    if (rule.single_map_ok && n.IsDefined() && n.IsMap()) {
      clear();
      ReadItem(n, path, 0, item);
      return;
    }
    if (!n.IsDefined() && !rule.required) return;
    const std::vector<YAML::Node> items = strict_yaml::ReadSequence(ctx_, n, path);
    if (items.size() < rule.min_items) Fail(ctx_, path, n, rule.too_few);
    clear();
    for (std::size_t i = 0; i < items.size(); ++i) {
      ReadItem(items[i], path + "[" + std::to_string(i) + "]", i, item);
    }
  }
  void Check(bool ok, const std::string& key, const std::string& message) override {
    if (!ok) Fail(ctx_, PathOf(key), Node(key), message);
  }
  void Require(const std::string& key, const std::string& message) override {
    // The error points at the map that lacks the key (no line for the document itself).
    if (!map().Has(key)) Fail(ctx_, PathOf(key), path_.empty() ? YAML::Node() : node_, message);
  }

 private:
  MapReader& map() {
    if (!map_) map_.emplace(ctx_, node_, path_);
    return *map_;
  }
  std::string PathOf(const std::string& key) { return key.empty() ? path_ : map().PathOf(key); }
  // The node at key (marked known), or this node for "".
  YAML::Node Node(const std::string& key) { return key.empty() ? node_ : map().Get(key); }

  void ReadItem(const YAML::Node& n, const std::string& path, std::size_t i, const Item& item) {
    YamlReader sub(ctx_, n, path, resolve_);
    item(sub, i);
    sub.Finish();
  }

  const Context& ctx_;
  YAML::Node node_;
  std::string path_;
  const PathResolver& resolve_;
  std::optional<MapReader> map_;
};

}  // namespace

void ReadYamlFields(const Context& ctx, const YAML::Node& node, const std::string& path,
                    const FieldVisitor::Body& body, const PathResolver& resolve) {
  YamlReader r(ctx, node, path, resolve);
  body(r);
  r.Finish();
}

}  // namespace pmvs
