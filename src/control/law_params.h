// The parameters a servo law owns: the block servo.<key> named on its line in law_list.inc, a
// struct with its own Fields (schema/fields.h) defined in the law's file. ServoConfig holds one of
// each registered block, at its defaults, so the parser, ToJson and the documentation test see
// every block, and a law with parameters edits no shared struct.
#pragma once
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace pmvs {

class FieldVisitor;

class LawParams {
 public:
  virtual ~LawParams() = default;
  virtual std::unique_ptr<LawParams> Clone() const = 0;
  // Walks the block's Fields.
  virtual void Describe(FieldVisitor& v) = 0;
};

// A law's block of type T; T's Fields(FieldVisitor&, T&) sits in T's namespace (found by
// argument-dependent lookup).
template <class T>
class LawParamsOf final : public LawParams {
 public:
  std::unique_ptr<LawParams> Clone() const override { return std::make_unique<LawParamsOf>(*this); }
  void Describe(FieldVisitor& v) override { Fields(v, value); }
  T value;
};

// Every registered law's block, with value semantics.
class LawParamsSet {
 public:
  LawParamsSet();  // the blocks of law_list.inc, at their defaults
  LawParamsSet(const LawParamsSet& other);
  LawParamsSet& operator=(const LawParamsSet& other);
  LawParamsSet(LawParamsSet&&) = default;
  LawParamsSet& operator=(LawParamsSet&&) = default;

  // The block of type T. Throws std::logic_error when no law registered one.
  template <class T>
  const T& Get() const {
    for (const Block& b : blocks_) {
      if (const auto* p = dynamic_cast<const LawParamsOf<T>*>(b.params.get())) return p->value;
    }
    throw std::logic_error("no law registered this parameter block");
  }
  template <class T>
  T& Mutable() {
    return const_cast<T&>(static_cast<const LawParamsSet&>(*this).Get<T>());
  }
  // Each block as the map servo.<key>.
  void Describe(FieldVisitor& v);

 private:
  struct Block {
    std::string key;
    std::unique_ptr<LawParams> params;
  };
  std::vector<Block> blocks_;
};

}  // namespace pmvs
