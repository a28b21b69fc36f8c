#include "loop/pose_error.h"

#include <cmath>

#include "core/pose.h"

namespace pmvs {

PoseError ComputePoseError(const Eigen::Isometry3d& world_T_desired,
                           const Eigen::Isometry3d& world_T_camera) {
  const Eigen::Isometry3d d_T_c = world_T_desired.inverse() * world_T_camera;
  PoseError e;
  e.translation_mm = 1000.0 * d_T_c.translation();
  e.rotation_deg = ThetaU(d_T_c.linear()) * (180.0 / M_PI);
  return e;
}

nlohmann::json ToJson(const PoseError& e) {
  auto vec = [](const Eigen::Vector3d& v) { return std::vector<double>{v.x(), v.y(), v.z()}; };
  return {{"translation_mm", vec(e.translation_mm)},
          {"rotation_deg", vec(e.rotation_deg)},
          {"translation_norm_mm", e.translation_norm_mm()},
          {"rotation_norm_deg", e.rotation_norm_deg()},
          {"rotation_convention", "theta-u of c*_T_c, degrees"}};
}

}  // namespace pmvs
