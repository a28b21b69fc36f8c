// The scene's depth as an interaction matrix takes it: 1/Z at each pixel (docs/domain.md,
// "Depth"). Either the plane 1/Z = A x + B y + C (eq. 11), the paper's assumption, or a depth
// image (metres along the optical axis per pixel, 0 where nothing is seen: NaN there, and the
// interaction matrices leave such a pixel out of their sums).
#pragma once
#include <cmath>

#include "core/image.h"
#include "core/intrinsics.h"

namespace pmvs {

class InverseDepth {
 public:
  InverseDepth(const Plane& plane) : plane_(plane) {}  // NOLINT: a plane is a depth model
  explicit InverseDepth(const DepthImage& depth) : depth_(&depth) {}

  // 1/Z at pixel (u, v), whose normalised coordinates are (x, y); NaN where the depth image has
  // no return.
  double operator()(int u, int v, double x, double y) const {
    if (depth_ == nullptr) return plane_.InverseDepth(x, y);
    const float z = (*depth_)(v, u);
    return z > 0 ? 1.0 / z : NAN;
  }
  bool is_plane() const { return depth_ == nullptr; }
  const Plane& plane() const { return plane_; }
  // The depth image; null for a plane.
  const DepthImage* image() const { return depth_; }

 private:
  Plane plane_;
  const DepthImage* depth_ = nullptr;
};

}  // namespace pmvs
