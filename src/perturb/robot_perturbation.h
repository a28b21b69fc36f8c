// Scenario key perturbations.robot (robot_perturbation.cc).
#pragma once
#include <optional>

namespace pmvs {

struct RobotPerturbation {
  std::optional<double> joint_velocity_saturation;  // rad/s (or m/s) cap on every joint
  std::optional<double> control_rate_hz;            // commands updated at this rate instead
};

}  // namespace pmvs
