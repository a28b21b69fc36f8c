// The servo law's output reaches the joints through MuJoCo's mjcb_control (MuJoCo 2.2.2 has no
// engine plugins). Between two camera frames the last camera twist is held in the camera frame,
// and at every physics step the callback maps it through the current site Jacobian
// (robot/jacobian_mapping.h), compensates gravity (qfrc_applied = qfrc_bias) and writes the
// velocity actuators' ctrl. mjcb_control is process-global: one servo run per process (campaigns
// run workers as processes), enforced by ScopedControlCallback.
#pragma once
#include <mujoco/mujoco.h>

#include "core/pose.h"
#include "robot/jacobian_mapping.h"

namespace pmvs {

struct ControlState {
  int site_id = -1;
  Vector6d v_c = Vector6d::Zero();  // the held camera twist (CV camera frame)
  MappingOptions mapping;
  bool gravity_compensation = true;
  JointVelocities last;             // the mapping of the last physics step
  long steps = 0;
  long limit_steps = 0;             // steps in which a joint was stopped at a position limit
};

// Installs the callback for its lifetime; throws SetupError if another is installed.
class ScopedControlCallback {
 public:
  explicit ScopedControlCallback(ControlState* state);
  ~ScopedControlCallback();
  ScopedControlCallback(const ScopedControlCallback&) = delete;
  ScopedControlCallback& operator=(const ScopedControlCallback&) = delete;
};

}  // namespace pmvs
