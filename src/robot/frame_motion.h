// How the camera moved over one frame, against the twist it was asked to hold: what every carrier
// of the camera reports (robot_model.h, and the plants' carriers, docs/architecture.md "The
// plant"). No MuJoCo here, so that the loop sees it without the simulator.
#pragma once
#include <cmath>

#include "core/pose.h"

namespace pmvs {

struct FrameMotion {
  Vector6d achieved = Vector6d::Zero();  // log(T0^-1 T1) / dt, CV camera frame
  // |achieved - commanded| / |commanded|; NaN when |commanded| is below kTrackingFloor.
  double tracking_error = NAN;
  bool joint_limit = false;     // a joint was held at a position limit against the command
  double sigma_min = NAN;       // smallest singular value of the site Jacobian (NaN: no joints)
  double velocity_scale = 1.0;  // the joint-velocity-limit scaling applied (1 = none)
};

// Twists smaller than this (m/s and rad/s together) have no meaningful relative tracking error.
constexpr double kTrackingFloor = 1e-6;

}  // namespace pmvs
