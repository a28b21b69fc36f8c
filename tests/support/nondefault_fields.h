// A FieldVisitor (schema/fields.h) that gives every key a valid value different from the one it
// has: numbers move inside their range, booleans flip, choices take the next allowed value,
// optional values and maps appear, and every list gets one item (filled the same way). Walking a
// struct's Fields with it covers each key of the schema, including keys added later, without a list
// of keys in the test. Checks between keys are not solved: a test fixes those few by hand.
#pragma once
#include <cmath>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "schema/fields.h"

namespace pmvs::test {

class NonDefaultFiller final : public FieldVisitor {
 public:
  // path_for(key path, current value) gives Path keys an existing file.
  using PathFor = std::function<std::string(const std::string& key, const std::string& current)>;
  explicit NonDefaultFiller(PathFor path_for, std::string prefix = "")
      : path_for_(std::move(path_for)), prefix_(std::move(prefix)) {}

  void Double(const std::string&, double& v, const Range& r) override { v = Move(v, r, 0); }
  void Double(const std::string&, std::optional<double>& v, const Range& r) override {
    v = v ? Move(*v, r, 0) : Fresh(r);
  }
  void Integer(const std::string&, long long& v, long long lo, long long hi) override {
    v = v + 1 <= hi ? v + 1 : v - 1;
    if (v < lo) v = lo;
  }
  void Integer(const std::string& key, std::optional<long long>& v, long long lo,
               long long hi) override {
    long long t = v ? *v : lo;
    if (!v) {
      v = t;
      return;
    }
    Integer(key, t, lo, hi);
    v = t;
  }
  void Bool(const std::string&, bool& v) override { v = !v; }
  void String(const std::string&, std::string& v, const TextCheck& check) override {
    for (const std::string& c : {v + "_x", std::string("x"), std::string("x=1")}) {
      if (c != v && (!check || check(c).empty())) {
        v = c;
        return;
      }
    }
  }
  void OneOf(const std::string&, std::string& v, const std::vector<std::string>& allowed) override {
    for (std::size_t i = 0; i < allowed.size(); ++i) {
      if (allowed[i] == v) {
        v = allowed[(i + 1) % allowed.size()];
        return;
      }
    }
    v = allowed.back();  // a fresh list item: the last choice, unlike a list's usual first
  }
  // An unset choice takes the last allowed value; a set one moves on as above.
  void OneOf(const std::string& key, std::optional<std::string>& v,
             const std::vector<std::string>& allowed) override {
    if (!v) {
      v = allowed.back();
      return;
    }
    OneOf(key, *v, allowed);
  }
  void NameList(const std::string&, std::vector<std::string>& v,
                const std::vector<std::string>& allowed) override {
    // The allowed names from the second on, in reverse: never the default, never a repeat.
    std::vector<std::string> out(allowed.rbegin(), allowed.rend() - 1);
    if (out == v || out.empty()) out = {allowed.front()};
    v = out;
  }
  void Path(const std::string& key, std::string& v) override { v = path_for_(PathOf(key), v); }
  void Numbers(const std::string&, double* v, int n, const Range& r, bool) override {
    for (int i = 0; i < n; ++i) v[i] = Move(v[i], r, i);
  }
  void OptionalNumbers(const std::string& key, bool& present, double* v, int n, const Range& r,
                       bool scalar_ok) override {
    present = true;
    Numbers(key, v, n, r, scalar_ok);
  }
  void Map(const std::string& key, const Body& body) override {
    NonDefaultFiller sub(path_for_, PathOf(key));
    body(sub);
  }
  void OptionalMap(const std::string& key, bool& present, const Body& body) override {
    present = true;
    Map(key, body);
  }
  void List(const std::string& key, const ListRule&, std::size_t,
            const std::function<void()>& clear, const Item& item) override {
    clear();
    NonDefaultFiller sub(path_for_, PathOf(key) + "[]");
    item(sub, 0);
  }
  void Check(bool, const std::string&, const std::string&) override {}
  void Require(const std::string&, const std::string&) override {}

 private:
  static bool In(double v, const Range& r) {
    return std::isfinite(v) && (r.lo_open ? v > r.lo : v >= r.lo) &&
           (r.hi_open ? v < r.hi : v <= r.hi);
  }
  // A value in the range, not v; component i of a vector moves a little more than i - 1, so
  // ordered pairs ([u0, v0, u1, v1], [min, max]) stay ordered.
  static double Move(double v, const Range& r, int i) {
    const double mid = std::isfinite(r.lo) && std::isfinite(r.hi) ? 0.5 * (r.lo + r.hi) : 1.0;
    const double grown = v != 0 ? v * (1.25 + 0.125 * i) : 0.25 + 0.125 * i;
    for (double c : {grown, 0.5 * v + 0.0625 * (i + 1), mid}) {
      if (c != v && In(c, r)) return c;
    }
    return v;
  }
  // A value for an optional number that had none.
  static double Fresh(const Range& r) {
    if (std::isfinite(r.lo) && std::isfinite(r.hi)) return 0.5 * (r.lo + r.hi);
    return std::isfinite(r.lo) ? r.lo + 1.0 : 1.0;
  }
  std::string PathOf(const std::string& key) const {
    if (key.empty()) return prefix_;
    return prefix_.empty() ? key : prefix_ + "." + key;
  }
  PathFor path_for_;
  std::string prefix_;
};

}  // namespace pmvs::test
