// Raw photometric moments m_pq = sum over pixels of x^p y^q I(x, y) dA (eq. 1), in normalised
// coordinates x = (u - cx) / fx, y = (v - cy) / fy with the pixel area element dA = 1 / (fx fy).
#pragma once
#include <Eigen/Core>
#include <optional>

#include "core/image.h"
#include "core/intrinsics.h"
#include "core/simd_dispatch.h"

namespace pmvs {

// A rectangle of pixels [u0, u1) x [v0, v1). An empty Roi (all zero) means the whole image.
struct Roi {
  int u0 = 0, v0 = 0, u1 = 0, v1 = 0;
  bool empty() const { return u1 <= u0 || v1 <= v0; }
};

struct MomentOptions {
  int order = 3;                  // highest p + q computed
  double intensity_scale = 1.0 / 255;  // I = scale * pixel value; 1/255 maps 8-bit to [0, 1]
  bool pixel_area = true;         // multiply by dA = 1/(fx fy); false gives plain pixel sums
  Roi roi;                        // empty: every pixel
  // The kernels (core/simd_dispatch.h); empty: ActiveSimdPath(). All give the same moments.
  std::optional<SimdPath> simd;
};

// The moments m_pq for p + q <= order, stored as m(p, q).
class Moments {
 public:
  Moments() = default;
  explicit Moments(int order) : order_(order), m_(Eigen::MatrixXd::Zero(order + 1, order + 1)) {}
  int order() const { return order_; }
  double operator()(int p, int q) const { return m_(p, q); }
  double& operator()(int p, int q) { return m_(p, q); }

 private:
  int order_ = -1;
  Eigen::MatrixXd m_;
};

// Throws InputError for an empty image, a bad order or bad intrinsics, and for an ROI outside
// the image. A zero image gives m00 = 0; callers that divide by m00 check it (features do).
Moments ComputeMoments(const Gray8Image& image, const Intrinsics& k, const MomentOptions& opt);
Moments ComputeMoments(const Gray8View& image, const Intrinsics& k, const MomentOptions& opt);
Moments ComputeMoments(const GrayImage& image, const Intrinsics& k, const MomentOptions& opt);

}  // namespace pmvs
