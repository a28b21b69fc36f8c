// Weighted moments: per pixel I w, then the row-sum scheme of eq. (1) in double,
//   S_p(v) = sum_u x_u^p w(x_u, y_v) I(u, v),   m_pq = dA sum_v y_v^q S_p(v).
// w is not separable (r^4 has the cross term 2 x^2 y^2), so it is evaluated per pixel; that and
// the n + 1 powers per pixel are the whole cost.
#include "moments/weighted_moments.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/error.h"

namespace pmvs {
namespace {

template <typename Image>
Moments Weighted(const Image& image, const Intrinsics& k, const MomentOptions& opt, double K) {
  if (image.rows() == 0 || image.cols() == 0) {
    throw InputError("weighted moments: the image is empty (0 pixels)");
  }
  if (opt.order < 0 || opt.order > 12) {
    throw InputError("weighted moments: order " + std::to_string(opt.order) +
                     " is out of range 0..12");
  }
  if (!(K >= 0) || !std::isfinite(K)) {
    throw InputError("weighted moments: K = " + std::to_string(K) + " must be finite and >= 0");
  }
  ValidateIntrinsics(k);
  Roi roi = opt.roi;
  if (roi.empty()) roi = {0, 0, static_cast<int>(image.cols()), static_cast<int>(image.rows())};
  if (roi.u0 < 0 || roi.v0 < 0 || roi.u1 > image.cols() || roi.v1 > image.rows()) {
    throw InputError("weighted moments: the region of interest lies outside the " +
                     std::to_string(image.cols()) + "x" + std::to_string(image.rows()) +
                     " image");
  }
  const int n = opt.order;
  const int w = roi.u1 - roi.u0;
  std::vector<double> xs(w), x2(w);
  for (int i = 0; i < w; ++i) {
    xs[i] = k.x(roi.u0 + i);
    x2[i] = xs[i] * xs[i];
  }
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + 1, n + 1);  // M(p, q) = sum_v y^q S_p(v)
  std::vector<double> S(n + 1), yq(n + 1);
  for (int v = roi.v0; v < roi.v1; ++v) {
    const double y = k.y(v), y2 = y * y;
    std::fill(S.begin(), S.end(), 0.0);
    for (int i = 0; i < w; ++i) {
      const double val = static_cast<double>(image(v, roi.u0 + i));
      if (val == 0) continue;
      const double r2 = x2[i] + y2;
      double t = val * std::exp(-K * r2 * r2);
      for (int p = 0; p <= n; ++p) {
        S[p] += t;
        t *= xs[i];
      }
    }
    yq[0] = 1;
    for (int q = 1; q <= n; ++q) yq[q] = yq[q - 1] * y;
    for (int p = 0; p <= n; ++p)
      for (int q = 0; p + q <= n; ++q) M(p, q) += yq[q] * S[p];
  }
  const double scale = opt.intensity_scale * (opt.pixel_area ? k.pixel_area() : 1.0);
  Moments m(n);
  for (int p = 0; p <= n; ++p)
    for (int q = 0; p + q <= n; ++q) m(p, q) = scale * M(p, q);
  return m;
}

}  // namespace

double InscribedRadius(const Intrinsics& k, int width, int height) {
  ValidateIntrinsics(k);
  const double left = (k.cx + 0.5) / k.fx, right = (width - 0.5 - k.cx) / k.fx;
  const double top = (k.cy + 0.5) / k.fy, bottom = (height - 0.5 - k.cy) / k.fy;
  const double r = std::min({left, right, top, bottom});
  if (!(r > 0)) throw InputError("weighted moments: the principal point is outside the image");
  return r;
}

double AutoWeightK(const Intrinsics& k, int width, int height, double border_weight) {
  if (!(border_weight > 0 && border_weight < 1)) {
    throw InputError("weighted moments: border weight must be in (0, 1)");
  }
  const double r = InscribedRadius(k, width, height);
  return -std::log(border_weight) / (r * r * r * r);
}

WeightLogGradient RadialWeightLogGradient(double K) {
  const Poly x = Poly::Monomial(1, 0), y = Poly::Monomial(0, 1);
  const Poly r2 = x * x + y * y;
  return {r2 * x * (-4 * K), r2 * y * (-4 * K)};
}

Moments ComputeWeightedMoments(const GrayImage& image, const Intrinsics& k,
                               const MomentOptions& opt, double K) {
  return Weighted(image, k, opt, K);
}

Moments ComputeWeightedMoments(const Gray8Image& image, const Intrinsics& k,
                               const MomentOptions& opt, double K) {
  return Weighted(image, k, opt, K);
}

}  // namespace pmvs
