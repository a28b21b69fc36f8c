#include "schema/json_fields.h"

namespace pmvs {
namespace {

using nlohmann::json;

class JsonWriter final : public FieldVisitor {
 public:
  explicit JsonWriter(json& out) : out_(out) {}

  void Double(const std::string& key, double& v, const Range&) override { At(key) = v; }
  void Double(const std::string& key, std::optional<double>& v, const Range&) override {
    if (v) At(key) = *v;
  }
  void Integer(const std::string& key, long long& v, long long, long long) override { At(key) = v; }
  void Integer(const std::string& key, std::optional<long long>& v, long long, long long) override {
    if (v) At(key) = *v;
  }
  void Bool(const std::string& key, bool& v) override { At(key) = v; }
  void String(const std::string& key, std::string& v, const TextCheck&) override { At(key) = v; }
  void OneOf(const std::string& key, std::string& v, const std::vector<std::string>&) override {
    At(key) = v;
  }
  void OneOf(const std::string& key, std::optional<std::string>& v,
             const std::vector<std::string>&) override {
    if (v) At(key) = *v;
  }
  void NameList(const std::string& key, std::vector<std::string>& v,
                const std::vector<std::string>&) override {
    At(key) = v;
  }
  void Path(const std::string& key, std::string& v) override { At(key) = v; }
  void Numbers(const std::string& key, double* v, int n, const Range&, bool) override {
    json a = json::array();
    for (int i = 0; i < n; ++i) a.push_back(v[i]);
    At(key) = a;
  }
  void OptionalNumbers(const std::string& key, bool& present, double* v, int n, const Range& r,
                       bool scalar_ok) override {
    if (present) Numbers(key, v, n, r, scalar_ok);
  }
  void Map(const std::string& key, const Body& body) override {
    json& m = At(key);
    m = json::object();
    JsonWriter sub(m);
    body(sub);
  }
  void OptionalMap(const std::string& key, bool& present, const Body& body) override {
    if (present) Map(key, body);
  }
  void List(const std::string& key, const ListRule&, std::size_t size, const std::function<void()>&,
            const Item& item) override {
    json a = json::array();
    for (std::size_t i = 0; i < size; ++i) {
      json e = json::object();  // a scalar item overwrites it
      JsonWriter sub(e);
      item(sub, i);
      a.push_back(std::move(e));
    }
    At(key) = std::move(a);
  }
  void Check(bool, const std::string&, const std::string&) override {}
  void Require(const std::string&, const std::string&) override {}

 private:
  json& At(const std::string& key) { return key.empty() ? out_ : out_[key]; }
  json& out_;
};

class JsonReader final : public FieldVisitor {
 public:
  explicit JsonReader(const json& in) : in_(in) {}

  void Double(const std::string& key, double& v, const Range&) override {
    if (const json* j = Find(key)) v = j->get<double>();
  }
  void Double(const std::string& key, std::optional<double>& v, const Range&) override {
    if (const json* j = Find(key)) v = j->get<double>();
  }
  void Integer(const std::string& key, long long& v, long long, long long) override {
    if (const json* j = Find(key)) v = j->get<long long>();
  }
  void Integer(const std::string& key, std::optional<long long>& v, long long, long long) override {
    if (const json* j = Find(key)) v = j->get<long long>();
  }
  void Bool(const std::string& key, bool& v) override {
    if (const json* j = Find(key)) v = j->get<bool>();
  }
  void String(const std::string& key, std::string& v, const TextCheck&) override {
    if (const json* j = Find(key)) v = j->get<std::string>();
  }
  void OneOf(const std::string& key, std::string& v, const std::vector<std::string>&) override {
    String(key, v, {});
  }
  void OneOf(const std::string& key, std::optional<std::string>& v,
             const std::vector<std::string>&) override {
    if (const json* j = Find(key)) v = j->get<std::string>();
  }
  void NameList(const std::string& key, std::vector<std::string>& v,
                const std::vector<std::string>&) override {
    if (const json* j = Find(key)) v = j->get<std::vector<std::string>>();
  }
  void Path(const std::string& key, std::string& v) override { String(key, v, {}); }
  void Numbers(const std::string& key, double* v, int n, const Range&, bool) override {
    const json* j = Find(key);
    if (!j) return;
    for (int i = 0; i < n; ++i) v[i] = j->is_array() ? j->at(i).get<double>() : j->get<double>();
  }
  void OptionalNumbers(const std::string& key, bool& present, double* v, int n, const Range& r,
                       bool scalar_ok) override {
    if (!Find(key)) return;
    present = true;
    Numbers(key, v, n, r, scalar_ok);
  }
  void Map(const std::string& key, const Body& body) override {
    static const json kEmpty = json::object();
    const json* j = Find(key);
    JsonReader sub(j ? *j : kEmpty);
    body(sub);
  }
  void OptionalMap(const std::string& key, bool& present, const Body& body) override {
    if (!Find(key)) return;
    present = true;
    Map(key, body);
  }
  void List(const std::string& key, const ListRule&, std::size_t,
            const std::function<void()>& clear, const Item& item) override {
    const json* j = Find(key);
    if (!j) return;
    clear();
    if (j->is_object()) {  // one map for a list of one
      JsonReader sub(*j);
      item(sub, 0);
      return;
    }
    for (std::size_t i = 0; i < j->size(); ++i) {
      JsonReader sub(j->at(i));
      item(sub, i);
    }
  }
  void Check(bool, const std::string&, const std::string&) override {}
  void Require(const std::string&, const std::string&) override {}

 private:
  const json* Find(const std::string& key) const {
    if (key.empty()) return &in_;
    if (!in_.is_object()) return nullptr;
    auto it = in_.find(key);
    return it == in_.end() || it->is_null() ? nullptr : &*it;
  }
  const json& in_;
};

}  // namespace

json WriteJsonFields(const FieldVisitor::Body& body) {
  json j = json::object();
  JsonWriter w(j);
  body(w);
  return j;
}

void ReadJsonFields(const json& j, const FieldVisitor::Body& body) {
  JsonReader r(j);
  body(r);
}

}  // namespace pmvs
