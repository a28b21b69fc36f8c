// Bivariate polynomials sum c_ij x^i y^j, just enough algebra to derive interaction matrices
// symbolically: a moment of f(x, y) I has interaction row integral of I div(f xdot) (see
// moment_interaction.h), and f, xdot and the divergence are all polynomials.
#pragma once
#include <Eigen/Core>

namespace pmvs {

class Poly {
 public:
  Poly() : c_(Eigen::MatrixXd::Zero(1, 1)) {}
  // The monomial coef * x^i y^j.
  static Poly Monomial(int i, int j, double coef = 1.0);
  static Poly Constant(double c) { return Monomial(0, 0, c); }

  int degree_bound() const { return static_cast<int>(c_.rows()) - 1; }
  double coef(int i, int j) const {
    return (i < c_.rows() && j < c_.cols()) ? c_(i, j) : 0.0;
  }
  const Eigen::MatrixXd& coefficients() const { return c_; }

  Poly operator+(const Poly& o) const;
  Poly operator-(const Poly& o) const { return *this + o * -1.0; }
  Poly operator*(const Poly& o) const;
  Poly operator*(double s) const;
  Poly Dx() const;  // d/dx
  Poly Dy() const;  // d/dy

 private:
  explicit Poly(Eigen::MatrixXd c) : c_(std::move(c)) {}
  Eigen::MatrixXd c_;  // square, c_(i, j) multiplies x^i y^j
};

}  // namespace pmvs
