#include "moments/polynomial.h"

#include <algorithm>

namespace pmvs {
namespace {

Eigen::MatrixXd Grow(const Eigen::MatrixXd& c, int n) {
  Eigen::MatrixXd g = Eigen::MatrixXd::Zero(n, n);
  g.topLeftCorner(c.rows(), c.cols()) = c;
  return g;
}

}  // namespace

Poly Poly::Monomial(int i, int j, double coef) {
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(std::max(i, j) + 1, std::max(i, j) + 1);
  c(i, j) = coef;
  return Poly(c);
}

Poly Poly::operator+(const Poly& o) const {
  const int n = std::max(c_.rows(), o.c_.rows());
  return Poly(Grow(c_, n) + Grow(o.c_, n));
}

Poly Poly::operator*(const Poly& o) const {
  const int n = c_.rows() + o.c_.rows() - 1;
  Eigen::MatrixXd r = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < c_.rows(); ++i)
    for (int j = 0; j < c_.cols(); ++j) {
      if (c_(i, j) == 0) continue;
      for (int k = 0; k < o.c_.rows(); ++k)
        for (int l = 0; l < o.c_.cols(); ++l) r(i + k, j + l) += c_(i, j) * o.c_(k, l);
    }
  return Poly(r);
}

Poly Poly::operator*(double s) const { return Poly(c_ * s); }

Poly Poly::Dx() const {
  Eigen::MatrixXd r = Eigen::MatrixXd::Zero(c_.rows(), c_.cols());
  for (int i = 1; i < c_.rows(); ++i) r.row(i - 1) = i * c_.row(i);
  return Poly(r);
}

Poly Poly::Dy() const {
  Eigen::MatrixXd r = Eigen::MatrixXd::Zero(c_.rows(), c_.cols());
  for (int j = 1; j < c_.cols(); ++j) r.col(j - 1) = j * c_.col(j);
  return Poly(r);
}

}  // namespace pmvs
