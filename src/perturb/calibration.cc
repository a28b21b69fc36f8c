// Calibration errors: what the controller believes (intrinsics, Z*, hand-eye rotation).
#include <cmath>

#include <Eigen/Geometry>

#include "perturb/perturb_internal.h"

namespace pmvs {

Intrinsics PerturbIntrinsics(const CalibrationPerturbation& c, const Intrinsics& t) {
  Intrinsics k = t;
  k.fx *= c.fx_scale;
  k.fy *= c.fy_scale;
  k.cx += c.cx_offset_px;
  k.cy += c.cy_offset_px;
  return k;
}

// true_camera_R_believed_camera = Rx Ry Rz (hand_eye_rotation_deg).
Eigen::Matrix3d HandEyeRotation(const CalibrationPerturbation& c) {
  const Eigen::Vector3d a = c.hand_eye_rotation_deg * M_PI / 180.0;
  return (Eigen::AngleAxisd(a(0), Eigen::Vector3d::UnitX()) *
          Eigen::AngleAxisd(a(1), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(a(2), Eigen::Vector3d::UnitZ()))
      .toRotationMatrix();
}

}  // namespace pmvs
