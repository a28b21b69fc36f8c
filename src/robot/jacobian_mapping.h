// From a camera twist to joint velocities. The twist v_c = (v, w) is in the CV camera frame
// (docs/domain.md, "Frames"); it is rotated into the world frame and mapped through the damped
// pseudo-inverse of the 6 x nv site Jacobian [jacp; jacr] of the site "optical_center".
#pragma once
#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include "core/pose.h"

namespace pmvs {

struct MappingOptions {
  // Damped least squares (Maciejewski & Klein): no damping while sigma_min >= sigma_threshold,
  // then lambda^2 = (1 - (sigma_min / sigma_threshold)^2) * max_damping^2.
  double sigma_threshold = 0.05;
  double max_damping = 0.05;
  // A joint within this distance of a limit counts as at the limit (m or rad).
  double limit_margin = 1e-4;
};

struct JointVelocities {
  Eigen::VectorXd qdot;         // nv, after limit stops and scaling
  double scale = 1;             // factor (<= 1) applied so every |qdot_i| <= its ctrlrange
  double sigma_min = 0;         // smallest singular value of the site Jacobian
  double condition = 0;         // sigma_max / sigma_min (inf when singular)
  double damping = 0;           // lambda used
  std::vector<bool> at_limit;   // per dof: at a position limit and commanded outward, stopped
  bool stopped_at_limit = false;
  bool non_finite_input = false;  // the twist had NaN/inf: qdot is zero
};

// Needs the position-dependent quantities of d (mj_kinematics + mj_comPos, e.g. mj_forward or
// mj_step1). Joint-velocity limits are the velocity actuators' ctrlrange.
JointVelocities MapCameraTwist(const mjModel* m, const mjData* d, int site_id, const Vector6d& v_c,
                               const MappingOptions& options = {});

// The 6 x nv Jacobian of the site, [jacp; jacr], in the world frame.
Eigen::Matrix<double, 6, Eigen::Dynamic> SiteJacobian(const mjModel* m, const mjData* d, int site_id);

}  // namespace pmvs
