// The one-line InputError message of f(), or "" when f returns without one: for the tests of
// what a reader refuses and how it says so.
#pragma once
#include <string>

#include "core/error.h"

namespace pmvs::test {

template <typename F>
std::string ErrorOf(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace pmvs::test
