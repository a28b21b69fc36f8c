// Separable evaluation of eq. (1): for every row v, the row sums S_p(v) = sum_u x_u^p I(u, v) are
// one matrix product of the row block with a table of x^p; then m_pq = sum_v y_v^q S_p(v) is a
// second, tiny product. About (order + 1) multiply-adds per pixel, all in Eigen's GEMM kernels.
#include "moments/moments.h"

#include <string>

#include "core/error.h"

namespace pmvs {
namespace {

constexpr int kBlockRows = 32;

// Columns 0..order hold t^k for t = (i + first - c) / f.
Eigen::MatrixXd PowerTable(int first, int count, double c, double f, int order) {
  Eigen::MatrixXd P(count, order + 1);
  for (int i = 0; i < count; ++i) {
    const double t = (first + i - c) / f;
    double tk = 1;
    for (int k = 0; k <= order; ++k, tk *= t) P(i, k) = tk;
  }
  return P;
}

template <typename Image>
Moments Compute(const Image& image, const Intrinsics& k, const MomentOptions& opt) {
  if (image.rows() == 0 || image.cols() == 0) {
    throw InputError("moments: the image is empty (0 pixels)");
  }
  if (opt.order < 0 || opt.order > 12) {
    throw InputError("moments: order " + std::to_string(opt.order) + " is out of range 0..12");
  }
  ValidateIntrinsics(k);
  Roi roi = opt.roi;
  if (roi.empty()) roi = {0, 0, static_cast<int>(image.cols()), static_cast<int>(image.rows())};
  if (roi.u0 < 0 || roi.v0 < 0 || roi.u1 > image.cols() || roi.v1 > image.rows()) {
    throw InputError("moments: the region of interest lies outside the " +
                     std::to_string(image.cols()) + "x" + std::to_string(image.rows()) +
                     " image");
  }
  const int w = roi.u1 - roi.u0, h = roi.v1 - roi.v0, n = opt.order;
  const Eigen::MatrixXd X = PowerTable(roi.u0, w, k.cx, k.fx, n);  // w x (n+1)
  const Eigen::MatrixXd Y = PowerTable(roi.v0, h, k.cy, k.fy, n);  // h x (n+1)
  Eigen::MatrixXd S(h, n + 1);                                     // S(v, p) = S_p(v)
  Eigen::MatrixXd block(kBlockRows, w);
  for (int v0 = 0; v0 < h; v0 += kBlockRows) {
    const int rows = std::min(kBlockRows, h - v0);
    block.topRows(rows) =
        image.block(roi.v0 + v0, roi.u0, rows, w).template cast<double>().matrix();
    S.middleRows(v0, rows).noalias() = block.topRows(rows) * X;
  }
  const Eigen::MatrixXd M = Y.transpose() * S;  // M(q, p) = sum_v y^q S_p(v)
  const double scale = opt.intensity_scale * (opt.pixel_area ? k.pixel_area() : 1.0);
  Moments m(n);
  for (int p = 0; p <= n; ++p) {
    for (int q = 0; p + q <= n; ++q) m(p, q) = scale * M(q, p);
  }
  return m;
}

}  // namespace

Moments ComputeMoments(const Gray8Image& image, const Intrinsics& k, const MomentOptions& opt) {
  return Compute(image, k, opt);
}

Moments ComputeMoments(const GrayImage& image, const Intrinsics& k, const MomentOptions& opt) {
  return Compute(image, k, opt);
}

}  // namespace pmvs
