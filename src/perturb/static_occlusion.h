// Scenario key perturbations.static_occlusion (static_occlusion.cc).
#pragma once
#include <Eigen/Core>

namespace pmvs {

// A rectangle of the texture painted over for the whole run (but not in the desired image).
struct StaticOcclusion {
  Eigen::Vector4d rect_uv = Eigen::Vector4d(0.0, 0.0, 0.0, 0.0);  // u0 v0 u1 v1, texture fraction
  double gray = 0.0;                                              // 0..255
};

}  // namespace pmvs
