#include "robot/camera_pose.h"

namespace pmvs {
namespace {

Eigen::Isometry3d FromMujoco(const mjtNum* pos, const mjtNum* xmat) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(pos[0], pos[1], pos[2]);
  // xmat is row-major 3x3.
  T.linear() = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(xmat) *
               MujocoToCvRotation();
  return T;
}

}  // namespace

Eigen::Isometry3d CameraPoseFromSite(const mjData* d, int site_id) {
  return FromMujoco(d->site_xpos + 3 * site_id, d->site_xmat + 9 * site_id);
}

Eigen::Isometry3d CameraPoseFromCamera(const mjData* d, int cam_id) {
  return FromMujoco(d->cam_xpos + 3 * cam_id, d->cam_xmat + 9 * cam_id);
}

}  // namespace pmvs
