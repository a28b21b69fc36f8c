// Scenario key perturbations.occluders (occluders.cc).
#pragma once
#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

namespace pmvs {

struct OccluderWaypoint {
  double t_s = 0.0;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  // world frame
};

// A moving body between camera and target; its position is interpolated linearly along the path
// and held at the ends.
enum class OccluderShape { kBox, kSphere, kCylinder };
const std::vector<std::pair<std::string, OccluderShape>>& OccluderShapeNames();

struct Occluder {
  OccluderShape shape = OccluderShape::kBox;  // MuJoCo geom size semantics
  Eigen::Vector3d size = Eigen::Vector3d::Constant(0.05);
  Eigen::Vector4d rgba = Eigen::Vector4d(0.5, 0.5, 0.5, 1.0);
  std::vector<OccluderWaypoint> path;  // t_s strictly increasing, at least one
};

}  // namespace pmvs
