// The orthogonal moments' interaction matrices (features/orthogonal_moments.h): on the plane,
// from the gradient's moments, and with a depth per pixel; and the orthogonal moments as a dense
// feature (features/dense_feature.h).
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/error.h"
#include "features/dense_feature.h"
#include "features/dense_kernels.h"
#include "features/orthogonal_moments.h"
#include "features/orthogonal_moments_internal.h"

namespace pmvs {

using dom_detail::AxisFunctions;
using dom_detail::kDiff;
using dom_detail::kScale;
using dom_detail::RowMajor;
using dom_detail::Support;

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

DenseFeatureValue DenseOrthogonalMoments(const GrayImage& I, const Intrinsics& k,
                                         const InverseDepth& zi, const DenseSettings& p) {
  const DomGrid grid = MakeDomGrid(I.cols(), I.rows(), p.border_px);
  const DomImageStats st = ComputeDomImageStats(p.reference ? *p.reference : I, grid);
  DomAxisParameters qx, qy;
  PlaceDomParameters(p.family, st, st, grid, qx, qy);
  const DomBasis basis = MakeDomBasis(p.family, grid, p.order + 2, qx, qy);
  const DomProjection proj = ProjectDom(I, k, basis, true);
  DenseFeatureValue out;
  out.s = DomMoments(proj, p.order);
  out.L = zi.is_plane() ? DomInteraction(proj, basis, k, zi.plane(), p.order)
                        : DomInteractionPerPixel(I, proj, k, basis, zi, p.order);
  return out;
}

}  // namespace pmvs
