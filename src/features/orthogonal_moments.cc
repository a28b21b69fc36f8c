#include "features/orthogonal_moments.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "core/error.h"
#include "features/dense_kernels.h"

namespace pmvs {
namespace {

constexpr double kScale = 1.0 / 255.0;  // intensities on [0, 1]

// The sixth-order central difference of features/photometric_interaction.h,
// (D f)(u) = sum_k c_k f(u + k), k = -3..3.
constexpr double kDiff[7] = {-1 / 60.0, 9 / 60.0, -45 / 60.0, 0, 45 / 60.0, -9 / 60.0, 1 / 60.0};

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

// The columns of `t` (rows n, grid indices x) placed at the image pixels border + x of an axis of
// `size` pixels, and, when d, the adjoint of the difference operator applied to them:
// sum_u T(u) (D f)(u) = sum_u' f(u') Dt(u'), Dt(u') = sum_k c_k T(u' - k).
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

using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// The rows of B that hold a value above 1e-20 of its largest: [lo, hi).
template <class M>
void Support(const M& B, int& lo, int& hi) {
  const Eigen::VectorXd r = B.cwiseAbs().rowwise().maxCoeff();
  const double tiny = 1e-20 * r.maxCoeff();
  lo = 0;
  hi = static_cast<int>(r.size());
  while (lo < hi && !(r(lo) > tiny)) ++lo;
  while (hi > lo && !(r(hi - 1) > tiny)) --hi;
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

namespace {

// x t_n = sum X(n, n') t_n' on the first S functions: x = (border + i - cx) / fx, i t_n by the
// recurrence.
Eigen::MatrixXd Multiplier(const DomPolynomials& P, int border, double f, double c, int S) {
  Eigen::MatrixXd X = Eigen::MatrixXd::Zero(S, S);
  for (int n = 0; n < S; ++n) {
    X(n, n) = (P.b(n) + border - c) / f;
    if (n + 1 < S) X(n, n + 1) = X(n + 1, n) = P.a(n + 1) / f;
  }
  return X;
}

void RequireGradient(const DomProjection& p, int order) {
  const int S = order + 3;
  if (!p.has_gradient || p.Mx.rows() < S || p.Mx.cols() < S) {
    throw MathError("orthogonal moments: the interaction of order " + std::to_string(order) +
                    " needs the gradient's moments to order " + std::to_string(order + 2));
  }
}

// eq. (13) summed against t_n t_m, one row per moment: the rotational columns from the gradient's
// moments Mx, My, the translational ones from ZMx = sum t_n t_m I_x / Z and ZMy (S x S each).
// A factor x acts on the row index n (X M), y on the column index m (M Y).
Eigen::MatrixXd Combine(const Eigen::MatrixXd& X, const Eigen::MatrixXd& Y, const Eigen::MatrixXd& Mx,
                        const Eigen::MatrixXd& My, const Eigen::MatrixXd& ZMx,
                        const Eigen::MatrixXd& ZMy, int order) {
  // vx vy vz wx wy wz
  const Eigen::MatrixXd cols[6] = {
      ZMx,
      ZMy,
      -(X * ZMx + ZMy * Y),
      -(X * Mx * Y) - My - My * Y * Y,
      Mx + X * X * Mx + X * My * Y,
      X * My - Mx * Y,
  };
  const std::vector<std::pair<int, int>> idx = DomIndices(order);
  Eigen::MatrixXd L(idx.size(), 6);
  for (size_t i = 0; i < idx.size(); ++i)
    for (int c = 0; c < 6; ++c) L(i, c) = cols[c](idx[i].first, idx[i].second);
  return L;
}

}  // namespace

Eigen::MatrixXd DomInteraction(const DomProjection& p, const DomBasis& basis, const Intrinsics& k,
                               const Plane& plane, int order) {
  RequireGradient(p, order);
  const int S = order + 3, border = basis.grid.border;
  const Eigen::MatrixXd X = Multiplier(basis.x, border, k.fx, k.cx, S),
                        Y = Multiplier(basis.y, border, k.fy, k.cy, S);
  const Eigen::MatrixXd Mx = p.Mx.topLeftCorner(S, S), My = p.My.topLeftCorner(S, S);
  // 1/Z = A x + B y + C.
  auto Z = [&](const Eigen::MatrixXd& M) -> Eigen::MatrixXd {
    return plane.A * (X * M) + plane.B * (M * Y) + plane.C * M;
  };
  return Combine(X, Y, Mx, My, Z(Mx), Z(My), order);
}

Eigen::MatrixXd DomInteractionPerPixel(const GrayImage& I, const DomProjection& p,
                                       const Intrinsics& k, const DomBasis& basis,
                                       const InverseDepth& zi, int order) {
  const DomGrid& g = basis.grid;
  if (I.cols() != g.width || I.rows() != g.height) {
    throw MathError("orthogonal moments: image size changed since teach");
  }
  RequireGradient(p, order);
  const int S = order + 3, W = g.width, H = g.height;
  Eigen::MatrixXd Tx, Ty;
  AxisFunctions(basis.x.t.topRows(S), g.border, W, Tx, nullptr);
  AxisFunctions(basis.y.t.topRows(S), g.border, H, Ty, nullptr);
  const int nb = (S + 7) / 8 * 8;
  RowMajor Bx = RowMajor::Zero(W, nb);
  Bx.leftCols(S) = kScale * Tx;
  int u0, u1, v0, v1;
  Support(Bx, u0, u1);
  Support(Ty, v0, v1);
  // The gradient is zero but within 3 pixels of where I differs from its value at the support's
  // corner (a uniform background has none): the rows and columns of that, on the support.
  const float bg = I(v0, u0);
  int r0 = H, r1 = 0, q0 = W, q1 = 0;
  {
    const int a0 = std::max(u0 - 3, 0), a1 = std::min(u1 + 3, W);
    Eigen::ArrayXf columns = Eigen::ArrayXf::Zero(a1 - a0);
    for (int v = std::max(v0 - 3, 0); v < std::min(v1 + 3, H); ++v) {
      const Eigen::Map<const Eigen::ArrayXf> row(I.data() + static_cast<std::ptrdiff_t>(v) * W + a0,
                                                 a1 - a0);
      const Eigen::ArrayXf d = (row - bg).abs();
      if (d.maxCoeff() > 0) {
        r0 = std::min(r0, v);
        r1 = v + 1;
        columns = columns.max(d);
      }
    }
    int c = 0;
    while (c < a1 - a0 && !(columns(c) > 0)) ++c;
    q0 = a0 + c;
    c = a1 - a0;
    while (c > 0 && !(columns(c - 1) > 0)) --c;
    q1 = a0 + c;
  }
  r0 = std::max(r0 - 3, v0), r1 = std::min(r1 + 3, v1);
  q0 = std::max(q0 - 3, u0), q1 = std::min(q1 + 3, u1);
  if (r0 >= r1 || q0 >= q1) r0 = r1 = v0, q0 = q1 = u0;
  // I_x / Z and I_y / Z (pixel units) there, with the difference operator of ProjectDom's
  // gradient (I read as 0 beyond the image, as the adjoint there reads it); a pixel without a
  // return (Z = 0) adds nothing (1/Z = 0, the far plane's).
  const int w = q1 - q0, hr = r1 - r0;
  std::vector<float> gx(static_cast<size_t>(w) * hr), gy(gx.size());
  const float c1 = static_cast<float>(kDiff[4]), c2 = static_cast<float>(kDiff[5]),
              c3 = static_cast<float>(kDiff[6]);
  auto at = [&](int v, int u) -> float {
    return u >= 0 && u < W && v >= 0 && v < H ? I(v, u) : 0.0f;
  };
  std::vector<float> iz(w);
  const DepthImage* depth = zi.image();
  const Plane& plane = zi.plane();
  for (int v = r0; v < r1; ++v) {
    float* ox = gx.data() + static_cast<size_t>(v - r0) * w;
    float* oy = gy.data() + static_cast<size_t>(v - r0) * w;
    if (depth != nullptr) {
      const Eigen::Map<const Eigen::ArrayXf> z(depth->data() + static_cast<std::ptrdiff_t>(v) * W + q0, w);
      // 1/Z for Z > 0 and 0 for Z = 0, branch-free (a depth image holds no negative Z).
      Eigen::Map<Eigen::ArrayXf>(iz.data(), w) = z / (z * z).max(1e-30f);
    } else {
      const double y = (v - k.cy) / k.fy;
      for (int u = 0; u < w; ++u) {
        iz[u] = static_cast<float>(plane.InverseDepth((u + q0 - k.cx) / k.fx, y));
      }
    }
    // Columns whose 7-tap neighbourhood is inside the image, on rows whose is too: no bounds.
    const bool inner_rows = v >= 3 && v + 3 < H;
    const int ua = inner_rows ? std::max(q0, 3) : q1, ub = inner_rows ? std::min(q1, W - 3) : q1;
    auto slow = [&](int u) {
      const float dx = c1 * (at(v, u + 1) - at(v, u - 1)) + c2 * (at(v, u + 2) - at(v, u - 2)) +
                       c3 * (at(v, u + 3) - at(v, u - 3));
      const float dy = c1 * (at(v + 1, u) - at(v - 1, u)) + c2 * (at(v + 2, u) - at(v - 2, u)) +
                       c3 * (at(v + 3, u) - at(v - 3, u));
      ox[u - q0] = dx * iz[u - q0];
      oy[u - q0] = dy * iz[u - q0];
    };
    for (int u = q0; u < std::min(ua, q1); ++u) slow(u);
    if (ua < ub) {
      using Row = Eigen::Map<const Eigen::ArrayXf>;
      const int n = ub - ua;
      const float* r = I.data() + static_cast<std::ptrdiff_t>(v) * W + ua;
      const Row row(r - 3, n + 6), m1(r - W, n), m2(r - 2 * W, n), m3(r - 3 * W, n),
          p1(r + W, n), p2(r + 2 * W, n), p3(r + 3 * W, n), q(iz.data() + (ua - q0), n);
      Eigen::Map<Eigen::ArrayXf>(ox + (ua - q0), n) =
          (c1 * (row.segment(4, n) - row.segment(2, n)) + c2 * (row.segment(5, n) - row.segment(1, n)) +
           c3 * (row.segment(6, n) - row.segment(0, n))) * q;
      Eigen::Map<Eigen::ArrayXf>(oy + (ua - q0), n) =
          (c1 * (p1 - m1) + c2 * (p2 - m2) + c3 * (p3 - m3)) * q;
    }
    for (int u = std::max(ub, std::min(ua, q1)); u < q1; ++u) slow(u);
  }
  RowMajor Ax = RowMajor::Zero(hr, nb), Ay = RowMajor::Zero(hr, nb);
  if (hr > 0 && w > 0) {
    dense_kernels::ActiveKernels().project(gx.data(), w, hr, w, Bx.row(q0).data(), nb, Ax.data());
    dense_kernels::ActiveKernels().project(gy.data(), w, hr, w, Bx.row(q0).data(), nb, Ay.data());
  }
  const Eigen::MatrixXd Tyv = Ty.middleRows(r0, hr);
  const Eigen::MatrixXd ZMx = k.fx * (Ax.leftCols(S).transpose() * Tyv);
  const Eigen::MatrixXd ZMy = k.fy * (Ay.leftCols(S).transpose() * Tyv);
  const int border = g.border;
  const Eigen::MatrixXd X = Multiplier(basis.x, border, k.fx, k.cx, S),
                        Y = Multiplier(basis.y, border, k.fy, k.cy, S);
  return Combine(X, Y, p.Mx.topLeftCorner(S, S), p.My.topLeftCorner(S, S), ZMx, ZMy, order);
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
