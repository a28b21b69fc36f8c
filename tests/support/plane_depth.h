// The depth image of a plane, as a plant gives it (float metres along the optical axis at each
// pixel centre): for the tests that hold a law's per-pixel depth path against its plane form.
// Header-only, for the math tests too.
#pragma once
#include "core/image.h"
#include "core/intrinsics.h"

namespace pmvs::test {

inline DepthImage PlaneDepth(const Plane& p, const Intrinsics& k, int W, int H) {
  DepthImage Z(H, W);
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) Z(v, u) = static_cast<float>(1 / p.InverseDepth(k.x(u), k.y(v)));
  return Z;
}

}  // namespace pmvs::test
