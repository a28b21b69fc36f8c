#include "features/orthogonal_moments.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "core/error.h"
#include "features/dense_kernels.h"
#include "features/orthogonal_moments_internal.h"

namespace pmvs {

namespace dom_detail {

void AxisFunctions(const Eigen::MatrixXd& t, int border, int size, Eigen::MatrixXd& T,
                   Eigen::MatrixXd* D) {
  const int n = static_cast<int>(t.rows()), N = static_cast<int>(t.cols());
  T = Eigen::MatrixXd::Zero(size, n);
  T.middleRows(border, N) = t.transpose();
  if (!D) return;
  *D = Eigen::MatrixXd::Zero(size, n);
  for (int u = 0; u < size; ++u)
    for (int k = -3; k <= 3; ++k)
      if (k != 0 && u - k >= 0 && u - k < size) D->row(u) += kDiff[k + 3] * T.row(u - k);
}

}  // namespace dom_detail

namespace {

using dom_detail::AxisFunctions;
using dom_detail::kScale;
using dom_detail::RowMajor;
using dom_detail::Support;


// The Hahn recurrence's A_n and C_n (Koekoek, Lesky, Swarttouw, "Hypergeometric orthogonal
// polynomials and their q-analogues", 2010, section 9.5), M = N - 1 the last grid index.
double HahnA(double n, double al, double be, double M) {
  return (n + al + be + 1) * (n + al + 1) * (M - n) / ((2 * n + al + be + 1) * (2 * n + al + be + 2));
}
double HahnC(double n, double al, double be, double M) {
  if (n == 0) return 0;
  return n * (n + al + be + M + 1) * (n + be) / ((2 * n + al + be) * (2 * n + al + be + 1));
}

// b_n and a_n of the orthonormal recurrence x t_n = a_{n+1} t_{n+1} + b_n t_n + a_n t_{n-1}
// (docs/direct_laws.md, "The three-term recurrences").
void Recurrence(DomFamily f, int N, int order, const DomAxisParameters& q, Eigen::VectorXd& a,
                Eigen::VectorXd& b) {
  const double M = N - 1;
  a = Eigen::VectorXd::Zero(order + 2);
  b = Eigen::VectorXd::Zero(order + 1);
  const double al = f == DomFamily::kHahn ? q.alpha : 0, be = f == DomFamily::kHahn ? q.beta : 0;
  for (int n = 0; n <= order + 1; ++n) {
    double bn = 0, an2 = 0;
    if (f == DomFamily::kKrawtchouk) {
      bn = q.p * (M - n) + n * (1 - q.p);
      an2 = n * q.p * (1 - q.p) * (M - n + 1);
    } else {  // Tchebichef is Hahn with alpha = beta = 0
      bn = HahnA(n, al, be, M) + HahnC(n, al, be, M);
      an2 = n == 0 ? 0 : HahnA(n - 1, al, be, M) * HahnC(n, al, be, M);
    }
    if (n <= order) b(n) = bn;
    a(n) = std::sqrt(std::max(0.0, an2));
  }
}

// log of the weight w(x), up to a constant.
double LogWeight(DomFamily f, double x, double M, const DomAxisParameters& q) {
  switch (f) {
    case DomFamily::kTchebichef:
      return 0;
    case DomFamily::kKrawtchouk:
      return -std::lgamma(x + 1) - std::lgamma(M - x + 1) + x * std::log(q.p) +
             (M - x) * std::log(1 - q.p);
    case DomFamily::kHahn:
      return std::lgamma(q.alpha + x + 1) - std::lgamma(x + 1) + std::lgamma(q.beta + M - x + 1) -
             std::lgamma(M - x + 1);
  }
  return 0;
}

// The spread of a marginal about index c: the half width, in grid steps, of the window about c
// that first holds more than 99.73 % of the intensity (the paper's three sigma), the wider side.
int Spread(const Eigen::VectorXd& m, int c) {
  const double total = m.sum();
  const int N = static_cast<int>(m.size());
  double p = m(c) / total;
  int right = 0, left = 0;
  for (int i = 1; i <= N && p <= 0.9973; ++i) {
    if (c + i < N) p += m(c + i) / total, ++right;
    if (c - i >= 0) p += m(c - i) / total, ++left;
  }
  return std::max(right, left);
}

// Hahn's alpha + beta for a spread s on N points about the normalised centroid xc: log(t) linear
// in s through (3 sqrt(N xc (1 - xc)), log(20 (N - 1))) and (N - 1, log(0.01)).
double HahnScale(double s, int N, double xc) {
  const double s1 = 3 * std::sqrt(N * xc * (1 - xc)), s2 = N - 1;
  const double l1 = std::log(20.0 * (N - 1)), l2 = std::log(0.01);
  if (!(s2 - s1 > 1e-9)) return 0.01;
  return std::exp(l1 + (s - s1) * (l2 - l1) / (s2 - s1));
}

}  // namespace

const std::vector<std::pair<std::string, DomFamily>>& DomFamilyNames() {
  static const std::vector<std::pair<std::string, DomFamily>> names = {
      {"tchebichef", DomFamily::kTchebichef}, {"krawtchouk", DomFamily::kKrawtchouk},
      {"hahn", DomFamily::kHahn}};
  return names;
}

const char* DomFamilyName(DomFamily f) {
  switch (f) {
    case DomFamily::kTchebichef:
      return "tchebichef";
    case DomFamily::kKrawtchouk:
      return "krawtchouk";
    case DomFamily::kHahn:
      return "hahn";
  }
  return "?";
}

DomPolynomials ComputeDomPolynomials(DomFamily f, int N, int order, const DomAxisParameters& q) {
  if (N < 2 || order < 0 || order >= N) {
    throw MathError("orthogonal moments: order " + std::to_string(order) + " on " +
                    std::to_string(N) + " points");
  }
  if (f == DomFamily::kKrawtchouk && !(q.p > 0 && q.p < 1)) {
    throw MathError("orthogonal moments: Krawtchouk's p must lie in (0, 1)");
  }
  if (f == DomFamily::kHahn && !(q.alpha >= 0 && q.beta >= 0 && std::isfinite(q.alpha + q.beta))) {
    throw MathError("orthogonal moments: Hahn's alpha and beta must be finite and >= 0");
  }
  DomPolynomials P;
  Recurrence(f, N, order, q, P.a, P.b);
  const double M = N - 1;
  Eigen::VectorXd lw(N);
  for (int x = 0; x < N; ++x) lw(x) = LogWeight(f, x, M, q);
  const double top = lw.maxCoeff();
  Eigen::VectorXd t0 = (0.5 * (lw.array() - top)).exp();
  t0 /= t0.norm();  // sum_x t0^2 = 1: the weight normalised on the grid
  P.t.resize(order + 1, N);
  P.t.row(0) = t0.transpose();
  const Eigen::ArrayXd x = Eigen::ArrayXd::LinSpaced(N, 0, M);
  for (int n = 0; n < order; ++n) {
    Eigen::ArrayXd next = (x - P.b(n)) * P.t.row(n).transpose().array();
    if (n > 0) next -= P.a(n) * P.t.row(n - 1).transpose().array();
    P.t.row(n + 1) = (next / P.a(n + 1)).matrix().transpose();
  }
  return P;
}

std::vector<std::pair<int, int>> DomIndices(int order) {
  std::vector<std::pair<int, int>> idx;
  for (int n = 0; n <= order; ++n)
    for (int m = 0; m + n <= order; ++m) idx.emplace_back(n, m);
  return idx;
}

DomGrid MakeDomGrid(int width, int height, int border) {
  if (border < kPhotometricMargin || width - 2 * border < 2 || height - 2 * border < 2) {
    throw InputError("servo.dom.border_px: " + std::to_string(border) + " must be >= " +
                     std::to_string(kPhotometricMargin) + " and leave pixels in a " +
                     std::to_string(width) + "x" + std::to_string(height) + " image");
  }
  return DomGrid{width, height, border};
}

DomBasis MakeDomBasis(DomFamily f, const DomGrid& grid, int order, const DomAxisParameters& qx,
                      const DomAxisParameters& qy) {
  return DomBasis{grid, ComputeDomPolynomials(f, grid.nx(), order, qx),
                  ComputeDomPolynomials(f, grid.ny(), order, qy)};
}

DomProjection ProjectDom(const GrayImage& I, const Intrinsics& k, const DomBasis& basis,
                         bool with_gradient) {
  const DomGrid& g = basis.grid;
  if (I.cols() != g.width || I.rows() != g.height) {
    throw MathError("orthogonal moments: image size changed since teach");
  }
  Eigen::MatrixXd Tx, Dx, Ty, Dy;
  AxisFunctions(basis.x.t, g.border, g.width, Tx, with_gradient ? &Dx : nullptr);
  AxisFunctions(basis.y.t, g.border, g.height, Ty, with_gradient ? &Dy : nullptr);
  const int nx = static_cast<int>(Tx.cols()), ny = static_cast<int>(Ty.cols());
  const int nf = with_gradient ? 2 * nx : nx, nb = (nf + 7) / 8 * 8;
  // Row-major functions of u, padded to a multiple of 8 for the projection kernel.
  RowMajor Bx = RowMajor::Zero(g.width, nb);
  Bx.leftCols(nx) = kScale * Tx;
  if (with_gradient) Bx.middleCols(nx, nx) = kScale * Dx;
  Eigen::MatrixXd By(g.height, with_gradient ? 2 * ny : ny);
  By.leftCols(ny) = Ty;
  if (with_gradient) By.rightCols(ny) = Dy;
  // Only the rows and columns where the functions live (Krawtchouk's are local).
  int u0, u1, v0, v1;
  Support(Bx, u0, u1);
  Support(By, v0, v1);
  RowMajor A(v1 - v0, nb);  // rows v0..v1, one column per function
  dense_kernels::ActiveKernels().project(I.data() + static_cast<std::ptrdiff_t>(v0) * g.width + u0,
                                         g.width, v1 - v0, u1 - u0, Bx.row(u0).data(), nb,
                                         A.data());
  const Eigen::MatrixXd Tyv = Ty.middleRows(v0, v1 - v0);
  DomProjection p;
  p.phi = A.leftCols(nx).transpose() * Tyv;
  if (with_gradient) {
    p.Mx = k.fx * (A.middleCols(nx, nx).transpose() * Tyv);
    p.My = k.fy * (A.leftCols(nx).transpose() * Dy.middleRows(v0, v1 - v0));
    p.has_gradient = true;
  }
  return p;
}

Eigen::VectorXd DomMoments(const DomProjection& p, int order) {
  const std::vector<std::pair<int, int>> idx = DomIndices(order);
  Eigen::VectorXd s(idx.size());
  for (size_t i = 0; i < idx.size(); ++i) s(i) = p.phi(idx[i].first, idx[i].second);
  return s;
}

DomImageStats ComputeDomImageStats(const GrayImage& I, const DomGrid& g) {
  if (I.cols() != g.width || I.rows() != g.height) {
    throw MathError("orthogonal moments: image size changed since teach");
  }
  DomImageStats s;
  s.mx = Eigen::VectorXd::Zero(g.nx());
  s.my = Eigen::VectorXd::Zero(g.ny());
  for (int v = 0; v < g.ny(); ++v) {
    const float* row = I.data() + static_cast<std::ptrdiff_t>(v + g.border) * g.width + g.border;
    double sum = 0;
    for (int u = 0; u < g.nx(); ++u) {
      sum += row[u];
      s.mx(u) += row[u];
    }
    s.my(v) = sum;
  }
  const double total = s.mx.sum();
  if (!(total > 0)) throw MathError("orthogonal moments: the image is black");
  s.cx = Eigen::VectorXd::LinSpaced(g.nx(), 0, g.nx() - 1).dot(s.mx) / total;
  s.cy = Eigen::VectorXd::LinSpaced(g.ny(), 0, g.ny() - 1).dot(s.my) / total;
  return s;
}

void PlaceDomParameters(DomFamily f, const DomImageStats& cur, const DomImageStats& des,
                        const DomGrid& g, DomAxisParameters& qx, DomAxisParameters& qy) {
  auto axis = [&](double c_cur, double c_des, const Eigen::VectorXd& m_cur,
                  const Eigen::VectorXd& m_des, int N, DomAxisParameters& q) {
    const double lo = 0.5 / N;
    const double xc = std::clamp(0.5 * (c_cur + c_des) / (N - 1), lo, 1 - lo);
    if (f == DomFamily::kKrawtchouk) {
      q.p = xc;  // the binomial weight's mean (N - 1) p at the centroid
    } else if (f == DomFamily::kHahn) {
      const int c = static_cast<int>(std::lround(xc * (N - 1)));
      const double t =
          0.5 * (HahnScale(Spread(m_cur, c), N, xc) + HahnScale(Spread(m_des, c), N, xc));
      q.alpha = xc * t;
      q.beta = (1 - xc) * t;
    }
  };
  axis(cur.cx, des.cx, cur.mx, des.mx, g.nx(), qx);
  axis(cur.cy, des.cy, cur.my, des.my, g.ny(), qy);
}

}  // namespace pmvs
