// Scenario key perturbations.calibration (calibration.cc).
#pragma once
#include <Eigen/Core>

namespace pmvs {

// Errors in what the controller believes, not in the simulated world.
struct CalibrationPerturbation {
  double fx_scale = 1.0;
  double fy_scale = 1.0;
  double cx_offset_px = 0.0;
  double cy_offset_px = 0.0;
  double zstar_scale = 1.0;
  Eigen::Vector3d hand_eye_rotation_deg = Eigen::Vector3d::Zero();
};

}  // namespace pmvs
