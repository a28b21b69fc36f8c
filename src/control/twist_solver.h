// The classical control law v = -lambda pinv(L) e (eq. 35), on a chosen subset of the twist's
// degrees of freedom, with the gain optionally adaptive (ViSP's vpAdaptiveGain).
#pragma once
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "control/servo_config.h"
#include "core/pose.h"

namespace pmvs {

// Mask of the controlled twist components from names vx vy vz wx wy wz (InputError otherwise).
std::array<bool, 6> DofMask(const std::vector<std::string>& dof);

// The moment laws' lambda: (l0 - linf) exp(-l0' |e| / (l0 - linf)) + linf with the adaptive gain
// enabled, else the law's constant gain (servo.moments.gain, servo.weighted.gain).
double ServoGain(const AdaptiveGainConfig& adaptive, double gain, double error_norm);

struct TwistSolution {
  Vector6d v = Vector6d::Zero();
  double condition = 0;   // sigma_max / sigma_min of L restricted to the controlled columns
  bool singular = false;  // condition above the limit, or a non-finite entry
};

// v = -lambda pinv(L_sel) e over the selected columns; others are zero. A condition number above
// max_condition is reported singular and gives v = 0.
TwistSolution SolveTwist(const Eigen::MatrixXd& L, const Eigen::VectorXd& e,
                         const std::array<bool, 6>& mask, double lambda,
                         double max_condition = 1e8);

}  // namespace pmvs
