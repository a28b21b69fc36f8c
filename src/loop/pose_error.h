// The camera's pose error against the desired camera, expressed in the desired camera frame:
// c*_T_c = (w_T_c*)^-1 w_T_c; translation in mm, rotation as theta-u in degrees.
#pragma once
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

namespace pmvs {

struct PoseError {
  Eigen::Vector3d translation_mm = Eigen::Vector3d::Zero();
  Eigen::Vector3d rotation_deg = Eigen::Vector3d::Zero();  // theta-u
  double translation_norm_mm() const { return translation_mm.norm(); }
  double rotation_norm_deg() const { return rotation_deg.norm(); }
};

PoseError ComputePoseError(const Eigen::Isometry3d& world_T_desired,
                           const Eigen::Isometry3d& world_T_camera);
nlohmann::json ToJson(const PoseError& e);

}  // namespace pmvs
