#include "schema/field_keys.h"

namespace pmvs {
namespace {

class KeyLister final : public FieldVisitor {
 public:
  KeyLister(std::string prefix, std::vector<FieldKey>* out)
      : prefix_(std::move(prefix)), out_(out) {}

  void Double(const std::string& key, double&, const Range&) override { Value(key); }
  void Double(const std::string& key, std::optional<double>&, const Range&) override { Value(key); }
  void Integer(const std::string& key, long long&, long long, long long) override { Value(key); }
  void Integer(const std::string& key, std::optional<long long>&, long long, long long) override {
    Value(key);
  }
  void Bool(const std::string& key, bool&) override { Value(key); }
  void String(const std::string& key, std::string&, const TextCheck&) override { Value(key); }
  void OneOf(const std::string& key, std::string& v, const std::vector<std::string>& allowed) override {
    Value(key);
    if (!out_->empty() && out_->back().path == PathOf(key)) {
      out_->back().choices = allowed;
      out_->back().value = v;
    }
  }
  void OneOf(const std::string& key, std::optional<std::string>&,
             const std::vector<std::string>&) override {
    Value(key);
  }
  void NameList(const std::string& key, std::vector<std::string>&,
                const std::vector<std::string>&) override {
    Value(key);
  }
  void Path(const std::string& key, std::string&) override { Value(key); }
  void Numbers(const std::string& key, double*, int, const Range&, bool) override { Value(key); }
  void OptionalNumbers(const std::string& key, bool&, double*, int, const Range&, bool) override {
    Value(key);
  }
  void Map(const std::string& key, const Body& body) override {
    out_->push_back({PathOf(key), FieldKey::Kind::kMap});
    KeyLister sub(PathOf(key), out_);
    body(sub);
  }
  void OptionalMap(const std::string& key, bool& present, const Body& body) override {
    present = true;
    Map(key, body);
  }
  void List(const std::string& key, const ListRule&, std::size_t,
            const std::function<void()>& clear, const Item& item) override {
    out_->push_back({PathOf(key), FieldKey::Kind::kList});
    clear();
    KeyLister sub(PathOf(key) + "[]", out_);
    item(sub, 0);
  }
  void Check(bool, const std::string&, const std::string&) override {}
  void Require(const std::string&, const std::string&) override {}

 private:
  std::string PathOf(const std::string& key) const {
    if (key.empty()) return prefix_;
    return prefix_.empty() ? key : prefix_ + "." + key;
  }
  // A list of scalars names its items with key "": the list itself is the key.
  void Value(const std::string& key) {
    if (!key.empty()) out_->push_back({PathOf(key), FieldKey::Kind::kValue});
  }
  std::string prefix_;
  std::vector<FieldKey>* out_;
};

}  // namespace

std::vector<FieldKey> ListFieldKeys(const FieldVisitor::Body& body) {
  std::vector<FieldKey> out;
  KeyLister lister("", &out);
  body(lister);
  return out;
}

}  // namespace pmvs
