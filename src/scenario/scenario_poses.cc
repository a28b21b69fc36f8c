#include "scenario/scenario_poses.h"

#include <cmath>

#include "core/pose.h"

namespace pmvs {
namespace {

double Rad(double deg) { return deg * M_PI / 180.0; }

Eigen::Matrix3d RotationDeg(const Eigen::Vector3d& deg) {
  return RotationXYZ(Rad(deg.x()), Rad(deg.y()), Rad(deg.z()));
}

}  // namespace

Eigen::Isometry3d DesiredTargetPose(const Scenario& s) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = RotationXYZ(0, 0, Rad(s.desired.rotation_deg));
  T.translation() = Eigen::Vector3d(0, 0, s.desired.depth_m);
  return T;
}

Eigen::Isometry3d InitialTargetPose(const Scenario& s) {
  const Eigen::Isometry3d desired = DesiredTargetPose(s);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = RotationDeg(s.initial.rotation_deg) * desired.linear();
  T.translation() = desired.translation() + s.initial.translation_m;
  return T;
}

Eigen::Isometry3d TargetWorldPose(const Scenario& s) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = RotationDeg(s.target.rotation_deg);
  T.translation() = s.target.position_m;
  return T;
}

Eigen::Isometry3d DesiredCameraWorldPose(const Scenario& s) {
  return BodyToCvTarget(TargetWorldPose(s)) * DesiredTargetPose(s).inverse();
}

Eigen::Isometry3d InitialCameraWorldPose(const Scenario& s) {
  return BodyToCvTarget(TargetWorldPose(s)) * InitialTargetPose(s).inverse();
}

Eigen::Isometry3d BodyToCvTarget(const Eigen::Isometry3d& world_T_body) {
  Eigen::Isometry3d flip = Eigen::Isometry3d::Identity();
  flip.linear() = Eigen::Vector3d(1, -1, -1).asDiagonal();
  return world_T_body * flip;
}

}  // namespace pmvs
