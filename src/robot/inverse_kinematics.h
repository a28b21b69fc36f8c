// Places the camera at a world pose by setting qpos (numeric damped least squares on the site
// Jacobian, starting from the current qpos). Used to set initial and desired poses of a run.
#pragma once
#include <Eigen/Geometry>
#include <mujoco/mujoco.h>

namespace pmvs {

struct IkOptions {
  int max_iterations = 200;
  double tolerance = 1e-9;   // on the position error (m) and the rotation error (rad)
  double accept = 1e-6;      // residual above this after the iterations: unreachable
  double max_step = 0.3;     // largest joint change per iteration (m or rad): keeps DLS stable
};

struct IkResult {
  double position_error = 0;  // m
  double rotation_error = 0;  // rad
  int iterations = 0;
};

// world_T_camera in the CV convention (camera_pose.h). On success qpos holds the solution,
// qvel is zero and mj_forward has run. Throws InputError naming the pose when the residual stays
// above options.accept (out of reach or blocked by a joint limit; the joint is named).
IkResult PlaceCamera(const mjModel* m, mjData* d, int site_id, const Eigen::Isometry3d& world_T_camera,
                     const IkOptions& options = {});

}  // namespace pmvs
