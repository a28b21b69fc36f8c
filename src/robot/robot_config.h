// The robot's and the simulator's blocks of a scenario, `robot` and `physics` (scenarios/README.md
// documents every key): owned here, aggregated by the scenario. Fields (robot_config.cc) describes
// their keys (docs/schema.md).
#pragma once
#include <string>

#include "core/pose.h"

namespace pmvs {

class FieldVisitor;  // schema/fields.h

struct PhysicsConfig {
  double timestep = 0.002;
  bool gravity_compensation = true;
};

struct RobotConfig {
  // What carries the camera: a name in the robot models' registry (src/robot/robot_list.inc):
  // "gantry" (the MJCF gantry, joints, limits, velocity servos) or "free_camera" (moved exactly by
  // the commanded twist, no joints); or "raycast" (kRaycastModel, robot_names.h).
  std::string model = "gantry";
  Vector6d joint_velocity_limit = (Vector6d() << 0.5, 0.5, 0.5, 1, 1, 1).finished();
  double damping = 1e-3;  // damped least squares on the Jacobian
  // gantry: the factor on every velocity servo's kv (models/gantry.xml), so each joint tracks its
  // commanded velocity with time constant M / (servo_stiffness kv) (docs/robot_models.md, "The
  // servos' lag"). Euler integrates a servo only while servo_stiffness kv timestep / M < 2: the
  // gantry refuses a stiffness or timestep that comes within a tenth of it.
  double servo_stiffness = 1;
  // free_camera: the commanded twist is scaled down, all components alike, so that no
  // translation component exceeds max_linear_speed (m/s) and no rotation component
  // max_angular_speed (rad/s), as ViSP's vpRobot::saturateVelocities does for vpSimulatorCamera
  // (vpSimulatorCamera sets 1 m/s and 90 deg/s; docs/robot_models.md). 0 = no limit.
  double max_linear_speed = 0;
  double max_angular_speed = 0;
};

void Fields(FieldVisitor& v, PhysicsConfig& p);
void Fields(FieldVisitor& v, RobotConfig& r);

}  // namespace pmvs
