// One description per config struct (docs/schema.md). Each struct of a scenario or campaign has
// one function
//
//   void Fields(FieldVisitor& v, T& t);
//
// that names every key once, with its type, its range and the checks between keys. Everything
// that handles keys walks that function with a visitor: the strict YAML reader (yaml_fields.h),
// the JSON writer and reader (json_fields.h), the key lister (field_keys.h) behind the
// documentation test, and the tests' non-default filler. So a key cannot be parsed but not
// dumped, or dumped but not documented.
//
// Keys are relative to the map being visited; the key "" is the visited node itself (an item of a
// list of scalars). A struct's default member values are the keys' defaults: a reader leaves a
// field untouched when its key is absent.
#pragma once
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "io/value_range.h"

namespace pmvs {

// What a text value must be beyond a string: "" when it is fine, otherwise the error message
// ("must name a light"). Readers call it on the values they read.
using TextCheck = std::function<std::string(const std::string& value)>;

// How a list reads.
struct ListRule {
  std::size_t min_items = 0;   // fewer is an error, saying `too_few`
  bool required = false;       // an absent list counts as empty (else it keeps its default)
  bool single_map_ok = false;  // one map stands for a list of one
  std::string too_few;
};

class FieldVisitor {
 public:
  using Body = std::function<void(FieldVisitor&)>;
  using Item = std::function<void(FieldVisitor&, std::size_t index)>;
  virtual ~FieldVisitor() = default;

  virtual void Double(const std::string& key, double& v, const Range& range) = 0;
  virtual void Double(const std::string& key, std::optional<double>& v, const Range& range) = 0;
  virtual void Integer(const std::string& key, long long& v, long long lo, long long hi) = 0;
  virtual void Integer(const std::string& key, std::optional<long long>& v, long long lo,
                       long long hi) = 0;
  virtual void Bool(const std::string& key, bool& v) = 0;
  virtual void String(const std::string& key, std::string& v, const TextCheck& check = {}) = 0;
  virtual void OneOf(const std::string& key, std::string& v,
                     const std::vector<std::string>& allowed) = 0;
  // The same for a choice that may be unset (absent: nullopt).
  virtual void OneOf(const std::string& key, std::optional<std::string>& v,
                     const std::vector<std::string>& allowed) = 0;
  // Names, each from `allowed`, non-empty and without repeats.
  virtual void NameList(const std::string& key, std::vector<std::string>& v,
                        const std::vector<std::string>& allowed) = 0;
  // A file; the reader resolves it (absolute, known to exist). The value before is the default.
  virtual void Path(const std::string& key, std::string& v) = 0;
  // n numbers, or (scalar_ok) one number for all n.
  virtual void Numbers(const std::string& key, double* v, int n, const Range& range,
                       bool scalar_ok) = 0;
  virtual void OptionalNumbers(const std::string& key, bool& present, double* v, int n,
                               const Range& range, bool scalar_ok) = 0;
  // A nested map, and one that may be absent (present says whether it is).
  virtual void Map(const std::string& key, const Body& body) = 0;
  virtual void OptionalMap(const std::string& key, bool& present, const Body& body) = 0;
  // A sequence of `size` items. A reader calls clear() once it knows it replaces the list, then
  // item(visitor, i) for each i in order; every other visitor calls item(visitor, i) for the
  // existing items, or clear() and item(visitor, 0) to make one.
  virtual void List(const std::string& key, const ListRule& rule, std::size_t size,
                    const std::function<void()>& clear, const Item& item) = 0;
  // A constraint between keys, checked by readers: when !ok, the error names `key` ("" = this
  // map) and says `message`.
  virtual void Check(bool ok, const std::string& key, const std::string& message) = 0;
  // Readers: `key` must be present; `message` says what it needs.
  virtual void Require(const std::string& key, const std::string& message) = 0;

  // ---- typed conveniences over the above ----
  template <class I>
  void Int(const std::string& key, I& v, long long lo, long long hi) {
    long long t = static_cast<long long>(v);
    Integer(key, t, lo, hi);
    v = static_cast<I>(t);
  }
  void Int(const std::string& key, std::optional<int>& v, long long lo, long long hi) {
    std::optional<long long> t;
    if (v) t = *v;
    Integer(key, t, lo, hi);
    v.reset();
    if (t) v = static_cast<int>(*t);
  }
  template <int N>
  void Vector(const std::string& key, Eigen::Matrix<double, N, 1>& v, const Range& range,
              bool scalar_ok = false) {
    Numbers(key, v.data(), N, range, scalar_ok);
  }
  template <int N>
  void Vector(const std::string& key, std::optional<Eigen::Matrix<double, N, 1>>& v,
              const Range& range, bool scalar_ok = false) {
    bool present = v.has_value();
    Eigen::Matrix<double, N, 1> t = present ? *v : Eigen::Matrix<double, N, 1>::Zero();
    OptionalNumbers(key, present, t.data(), N, range, scalar_ok);
    v.reset();
    if (present) v = t;
  }
  // A struct T under `key` that may be absent; fields(visitor, T&) describes it.
  template <class T, class F>
  void Optional(const std::string& key, std::optional<T>& o, F fields) {
    bool present = o.has_value();
    OptionalMap(key, present, [&](FieldVisitor& sub) {
      if (!o) o.emplace();
      fields(sub, *o);
    });
    if (!present) o.reset();
  }
  // A list of T; item(visitor, T&, index) describes one, and may look at the ones before it.
  template <class T, class F>
  void ListOf(const std::string& key, std::vector<T>& list, const ListRule& rule, F item) {
    List(
        key, rule, list.size(), [&] { list.clear(); },
        [&](FieldVisitor& sub, std::size_t i) {
          if (i == list.size()) list.emplace_back();
          item(sub, list[i], i);
        });
  }
  // A closed set of names read into an enum once (no string is compared where it is used):
  // `names` pairs each name with its value; readers check the name, writers write it.
  template <class E>
  void Enum(const std::string& key, E& v, const std::vector<std::pair<std::string, E>>& names) {
    std::string text;
    std::vector<std::string> allowed;
    for (const auto& [name, value] : names) {
      allowed.push_back(name);
      if (value == v) text = name;
    }
    OneOf(key, text, allowed);
    for (const auto& [name, value] : names) {
      if (name == text) v = value;
    }
  }
  // The same for an enum that may be unset: absent reads as nullopt, nullopt writes nothing.
  template <class E>
  void Enum(const std::string& key, std::optional<E>& v,
            const std::vector<std::pair<std::string, E>>& names) {
    std::optional<std::string> text;
    std::vector<std::string> allowed;
    for (const auto& [name, value] : names) {
      allowed.push_back(name);
      if (v && value == *v) text = name;
    }
    OneOf(key, text, allowed);
    v.reset();
    for (const auto& [name, value] : names) {
      if (text && name == *text) v = value;
    }
  }
  // The name of an enum value in `names` ("" when absent).
  template <class E>
  static std::string NameOf(E v, const std::vector<std::pair<std::string, E>>& names) {
    for (const auto& [name, value] : names) {
      if (value == v) return name;
    }
    return "";
  }
  // A nested struct, described by its own Fields(visitor, T&) (found by argument-dependent
  // lookup, so it must be declared in T's namespace).
  template <class T>
  void Struct(const std::string& key, T& t) {
    Map(key, [&](FieldVisitor& sub) { Fields(sub, t); });
  }
};

}  // namespace pmvs
