#include "features/dense_moment_jets.h"

#include <array>
#include <cmath>
#include <vector>

#include "features/photometric_interaction.h"
#include "moments/weighted_moments.h"

namespace pmvs {

MomentJets DenseMomentJets(const Moments& m, const GrayImage& I, const Intrinsics& k,
                           const InverseDepth& zi, double intensity_scale, int order,
                           double weight_K) {
  // In double: the sums cancel to a small fraction of their terms.
  const PhotometricInteraction P = ComputePhotometricInteraction(I, k, zi, intensity_scale);
  const std::array<ImageD, 6>& LI = P.column;
  const int W = static_cast<int>(I.cols()), H = static_cast<int>(I.rows());
  const int n = order + 1;
  // sum over rows of y^q (sum over the row of x^p w L_I): the row sums R(p, c) first.
  std::vector<double> total(static_cast<size_t>(n) * n * 6, 0.0);  // (p, q, c)
  std::vector<double> R(static_cast<size_t>(n) * 6);
  std::vector<double> xp(static_cast<size_t>(W) * n);  // x^p per column
  for (int u = 0; u < W; ++u) {
    double x = k.x(u), xk = 1;
    for (int p = 0; p < n; ++p, xk *= x) xp[static_cast<size_t>(u) * n + p] = xk;
  }
  const int margin = kPhotometricMargin;  // L_I is zero there
  for (int v = margin; v < H - margin; ++v) {
    std::fill(R.begin(), R.end(), 0.0);
    const double y = k.y(v);
    for (int u = margin; u < W - margin; ++u) {
      const double w = weight_K > 0 ? RadialWeight(weight_K, k.x(u), y) : 1.0;
      const double* xu = &xp[static_cast<size_t>(u) * n];
      for (int c = 0; c < 6; ++c) {
        const double l = w * LI[c](v, u);
        for (int p = 0; p < n; ++p) R[p * 6 + c] += xu[p] * l;
      }
    }
    double yq = 1;
    for (int q = 0; q < n; ++q, yq *= y)
      for (int p = 0; p + q < n; ++p)
        for (int c = 0; c < 6; ++c) total[(p * n + q) * 6 + c] += yq * R[p * 6 + c];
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
