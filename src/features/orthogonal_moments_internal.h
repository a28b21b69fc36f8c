// What orthogonal_moments.cc and orthogonal_interaction.cc share: the intensity scale, the
// difference operator, the basis placed on an image axis, and where a basis lives.
#pragma once
#include <Eigen/Core>

namespace pmvs::dom_detail {

constexpr double kScale = 1.0 / 255.0;  // intensities on [0, 1]

// The sixth-order central difference of features/photometric_interaction.h,
// (D f)(u) = sum_k c_k f(u + k), k = -3..3.
constexpr double kDiff[7] = {-1 / 60.0, 9 / 60.0, -45 / 60.0, 0, 45 / 60.0, -9 / 60.0, 1 / 60.0};

// The columns of `t` (rows n, grid indices x) placed at the image pixels border + x of an axis of
// `size` pixels, and, when d, the adjoint of the difference operator applied to them:
// sum_u T(u) (D f)(u) = sum_u' f(u') Dt(u'), Dt(u') = sum_k c_k T(u' - k).
void AxisFunctions(const Eigen::MatrixXd& t, int border, int size, Eigen::MatrixXd& T,
                   Eigen::MatrixXd* D);

using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// The rows of B that hold a value above 1e-20 of its largest: [lo, hi).
template <class M>
inline void Support(const M& B, int& lo, int& hi) {
  const Eigen::VectorXd r = B.cwiseAbs().rowwise().maxCoeff();
  const double tiny = 1e-20 * r.maxCoeff();
  lo = 0;
  hi = static_cast<int>(r.size());
  while (lo < hi && !(r(lo) > tiny)) ++lo;
  while (hi > lo && !(r(hi - 1) > tiny)) --hi;
}

}  // namespace pmvs::dom_detail
