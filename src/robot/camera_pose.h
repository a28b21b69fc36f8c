// The camera pose world_T_camera in the computer-vision convention (x right, y down, z forward).
// MuJoCo's camera frame looks along -z with +y up: R_cv = R_mujoco * diag(1, -1, -1)
// (docs/domain.md, "Frames").
#pragma once
#include <Eigen/Geometry>
#include <mujoco/mujoco.h>

namespace pmvs {

// diag(1, -1, -1): the MuJoCo camera frame expressed... in either direction (it is its own inverse).
inline Eigen::Matrix3d MujocoToCvRotation() { return Eigen::Vector3d(1, -1, -1).asDiagonal(); }

// From a site that has the camera's orientation (the gantry's "optical_center"); needs
// mj_kinematics (or mj_forward) to have run.
Eigen::Isometry3d CameraPoseFromSite(const mjData* d, int site_id);
// From the MuJoCo camera itself (cam_xpos/cam_xmat, set by mj_camlight inside mj_forward).
Eigen::Isometry3d CameraPoseFromCamera(const mjData* d, int cam_id);

}  // namespace pmvs
