// The accepted values of a number in a config file, and how an error message says them.
#pragma once
#include <limits>

namespace pmvs {

// [lo, hi], with either end open; `words` says it for humans ("must be a positive finite number").
struct Range {
  double lo;
  double hi;
  bool lo_open;
  bool hi_open;
  const char* words;
};

inline Range AnyFinite() {
  const double inf = std::numeric_limits<double>::infinity();
  return {-inf, inf, true, true, "must be a finite number"};
}
inline Range Positive() {
  return {0.0, std::numeric_limits<double>::infinity(), true, true,
          "must be a positive finite number"};
}
inline Range NonNegative() {
  return {0.0, std::numeric_limits<double>::infinity(), false, true,
          "must be a non-negative finite number"};
}
inline Range Fraction() { return {0.0, 1.0, false, false, "must be a finite number in [0, 1]"}; }

}  // namespace pmvs
