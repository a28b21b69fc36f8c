#include "control/dense_step.h"

#include <algorithm>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <cmath>

#include "core/error.h"

namespace pmvs {

DenseStep SolveDenseStep(const Eigen::MatrixXd& H, const Eigen::VectorXd& Jte, double mu,
                         double lambda, double max_condition) {
  DenseStep out;
  out.x = Eigen::VectorXd::Zero(Jte.size());
  const Eigen::MatrixXd A = H + mu * Eigen::MatrixXd(H.diagonal().asDiagonal());
  if (!A.allFinite() || !Jte.allFinite() || A.rows() == 0) {
    out.singular = true;
    out.condition = INFINITY;
    return out;
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(A);
  const Eigen::VectorXd sv = svd.singularValues();
  out.condition = sv(sv.size() - 1) > 0 ? sv(0) / sv(sv.size() - 1) : INFINITY;
  if (!(out.condition < max_condition)) {
    out.singular = true;
    return out;
  }
  out.x = -lambda * A.ldlt().solve(Jte);
  return out;
}

double SlowestStepRate(const Eigen::MatrixXd& H, double mu, double lambda) {
  if (H.rows() == 0 || !H.allFinite() || (H.diagonal().array() <= 0).any()) return 0;
  const Eigen::VectorXd d = H.diagonal().cwiseSqrt().cwiseInverse();
  const Eigen::MatrixXd Hn = d.asDiagonal() * H * d.asDiagonal();
  const double nu = std::max(
      0.0, Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(Hn, Eigen::EigenvaluesOnly)
               .eigenvalues()(0));
  return nu + mu > 0 ? lambda * nu / (nu + mu) : 0;
}

bool AcceptDenseStep(const DenseStep& step, const std::string& what, ServoCommand& out) {
  out.condition = step.condition;
  if (!step.singular) return true;
  out.status = LawStatus::kSingular;
  out.message = what + " singular (no texture in view?)";
  return false;
}

Eigen::MatrixXd MaskedColumns(const Eigen::MatrixXd& L, const std::array<bool, 6>& mask,
                              int extra) {
  int n = 0;
  for (bool m : mask) n += m;
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(L.rows(), n + extra);
  int j = 0;
  for (int i = 0; i < 6; ++i)
    if (mask[i]) J.col(j++) = L.col(i);
  return J;
}

Vector6d UnmaskTwist(const Eigen::VectorXd& x, const std::array<bool, 6>& mask) {
  Vector6d v = Vector6d::Zero();
  int j = 0;
  for (int i = 0; i < 6; ++i)
    if (mask[i]) v(i) = x(j++);
  return v;
}

DenseImageFacts CompareImages(const GrayImage& I, const GrayImage& desired, int border,
                              const Intrinsics& k) {
  if (I.rows() != desired.rows() || I.cols() != desired.cols()) {
    throw MathError("dense law: image size changed since teach");
  }
  const int W = static_cast<int>(I.cols()), H = static_cast<int>(I.rows());
  double se = 0, sum = 0;
  for (int v = 0; v < H; ++v) {
    const float* a = I.data() + static_cast<std::ptrdiff_t>(v) * W;
    const float* b = desired.data() + static_cast<std::ptrdiff_t>(v) * W;
    // Per row in eight float lanes (each at most W / 8 terms), then in double.
    float row[8] = {0}, rowe[8] = {0};
    int u = 0;
    for (; u + 8 <= W; u += 8)
      for (int j = 0; j < 8; ++j) row[j] += a[u + j];
    for (; u < W; ++u) row[0] += a[u];
    if (v >= border && v < H - border) {
      u = border;
      for (; u + 8 <= W - border; u += 8)
        for (int j = 0; j < 8; ++j) rowe[j] += (a[u + j] - b[u + j]) * (a[u + j] - b[u + j]);
      for (; u < W - border; ++u) rowe[0] += (a[u] - b[u]) * (a[u] - b[u]);
    }
    for (int j = 0; j < 8; ++j) sum += row[j], se += rowe[j];
  }
  DenseImageFacts f;
  f.rms = std::sqrt(se / (double(W - 2 * border) * (H - 2 * border))) / 255.0;
  f.m00 = sum / 255.0 * k.pixel_area();
  return f;
}

}  // namespace pmvs
