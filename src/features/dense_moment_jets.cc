#include "features/dense_moment_jets.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "features/photometric_interaction.h"
#include "moments/weighted_moments.h"

namespace pmvs {
namespace {

// The sixth-order central difference of features/photometric_interaction.h.
inline double Central6(const float* p, std::ptrdiff_t step) {
  return (45.0 * (double(p[step]) - p[-step]) - 9.0 * (double(p[2 * step]) - p[-2 * step]) +
          (double(p[3 * step]) - p[-3 * step])) /
         60.0;
}

}  // namespace

MomentJets DenseMomentJets(const Moments& m, const GrayImage& I, const Intrinsics& k,
                           const InverseDepth& zi, double intensity_scale, int order,
                           double weight_K) {
  const int W = static_cast<int>(I.cols()), H = static_cast<int>(I.rows());
  const int n = order + 1, np = order + 3;  // moments p + q <= order; sums of x^p to order + 2
  // L_I's six entries (features/luminance.h, LuminanceRow) are Ix zi, Iy zi, -(x Ix + y Iy) zi,
  // -x y Ix - (1 + y^2) Iy, (1 + x^2) Ix + x y Iy, x Iy - y Ix: on a row (y fixed) the sum of
  // x^p w L_I needs only the row sums of x^p w Ix, x^p w Iy and of the same times zi.
  std::vector<double> sx(np), sy(np), tx(np), ty(np);
  std::vector<double> total(static_cast<size_t>(n) * n * 6, 0.0);  // (p, q, c)
  const int margin = kPhotometricMargin;  // L_I is zero there
  const double gx = intensity_scale * k.fx, gy = intensity_scale * k.fy;
  // The columns of each row's first and last non-zero pixel: a pixel whose 7-tap cross is all
  // zero (beyond those of rows v - 3..v + 3, widened by 3) has no gradient, so the sums skip it
  // and every row whose neighbours are black.
  std::vector<int> first(H, W), last(H, -1);
  for (int v = 0; v < H; ++v) {
    const float* row = I.data() + static_cast<std::ptrdiff_t>(v) * W;
    for (int u = 0; u < W; ++u)
      if (row[u] != 0) {
        first[v] = std::min(first[v], u);
        last[v] = u;
      }
  }
  for (int v = margin; v < H - margin; ++v) {
    int lo = W, hi = -1;
    for (int r = v - margin; r <= v + margin; ++r) lo = std::min(lo, first[r]), hi = std::max(hi, last[r]);
    if (hi < 0) continue;  // rows v - 3..v + 3 are black
    const int u0 = std::max(margin, lo - margin), u1 = std::min(W - margin, hi + margin + 1);
    std::fill(sx.begin(), sx.end(), 0.0);
    std::fill(sy.begin(), sy.end(), 0.0);
    std::fill(tx.begin(), tx.end(), 0.0);
    std::fill(ty.begin(), ty.end(), 0.0);
    const double y = k.y(v);
    const float* row = I.data() + static_cast<std::ptrdiff_t>(v) * W;
    for (int u = u0; u < u1; ++u) {
      const double dx = Central6(row + u, 1), dy = Central6(row + u, W);
      if (dx == 0 && dy == 0) continue;  // the black background: no term
      const double x = k.x(u);
      const double w = weight_K > 0 ? RadialWeight(weight_K, x, y) : 1.0;
      const double Ix = w * gx * dx, Iy = w * gy * dy;
      const double z = zi(u, v, x, y);
      if (std::isnan(z)) continue;  // no depth return: left out
      const double Ixz = Ix * z, Iyz = Iy * z;
      double xp = 1;
      for (int p = 0; p < np; ++p, xp *= x) {
        sx[p] += xp * Ix;
        sy[p] += xp * Iy;
        tx[p] += xp * Ixz;
        ty[p] += xp * Iyz;
      }
    }
    double yq = 1;
    for (int q = 0; q < n; ++q, yq *= y) {
      for (int p = 0; p + q < n; ++p) {
        double* t = &total[(p * n + q) * 6];
        t[0] += yq * tx[p];
        t[1] += yq * ty[p];
        t[2] -= yq * (tx[p + 1] + y * ty[p]);
        t[3] -= yq * (y * sx[p + 1] + (1 + y * y) * sy[p]);
        t[4] += yq * (sx[p] + sx[p + 2] + y * sy[p + 1]);
        t[5] += yq * (sy[p + 1] - y * sx[p]);
      }
    }
  }
  MomentJets jets(order);
  const double dA = k.pixel_area();
  for (int p = 0; p <= order; ++p) {
    for (int q = 0; p + q <= order; ++q) {
      Jet& j = jets(p, q);
      j.v = m(p, q);
      for (int c = 0; c < 6; ++c) j.L(c) = total[(p * n + q) * 6 + c] * dA;
    }
  }
  return jets;
}

}  // namespace pmvs
