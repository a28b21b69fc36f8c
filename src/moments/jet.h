// A "jet": a value together with its interaction row, d(value)/d(v_c), a 1x6 row over the camera
// twist. Arithmetic on jets is the chain rule, so a feature computed with jets carries its
// interaction matrix with it and the two cannot drift apart (docs/domain.md, "The interaction
// matrix of a moment"). Every operator below is the ordinary derivative rule of the operation it
// overloads.
#pragma once
#include <cmath>

#include <Eigen/Core>

namespace pmvs {

using Row6d = Eigen::Matrix<double, 1, 6>;

struct Jet {
  double v = 0;
  Row6d L = Row6d::Zero();

  Jet() = default;
  Jet(double value) : v(value) {}  // NOLINT: constants promote implicitly
  Jet(double value, const Row6d& row) : v(value), L(row) {}
};

inline Jet operator+(const Jet& a, const Jet& b) { return {a.v + b.v, a.L + b.L}; }
inline Jet operator-(const Jet& a, const Jet& b) { return {a.v - b.v, a.L - b.L}; }
inline Jet operator-(const Jet& a) { return {-a.v, -a.L}; }
inline Jet operator*(const Jet& a, const Jet& b) { return {a.v * b.v, a.v * b.L + b.v * a.L}; }
inline Jet operator/(const Jet& a, const Jet& b) {
  return {a.v / b.v, (a.L * b.v - a.v * b.L) / (b.v * b.v)};
}
inline Jet& operator+=(Jet& a, const Jet& b) { return a = a + b; }
inline Jet& operator-=(Jet& a, const Jet& b) { return a = a - b; }
inline Jet& operator*=(Jet& a, const Jet& b) { return a = a * b; }

inline Jet sqrt(const Jet& a) {
  const double s = std::sqrt(a.v);
  return {s, a.L / (2 * s)};
}
// a^k for a real exponent k.
inline Jet pow(const Jet& a, double k) {
  const double p = std::pow(a.v, k);
  return {p, k * std::pow(a.v, k - 1) * a.L};
}
inline Jet atan2(const Jet& y, const Jet& x) {
  const double r2 = x.v * x.v + y.v * y.v;
  return {std::atan2(y.v, x.v), (x.v * y.L - y.v * x.L) / r2};
}

}  // namespace pmvs
