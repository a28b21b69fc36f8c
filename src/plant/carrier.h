// What carries the plant's camera (docs/architecture.md, "The plant"; docs/robot_models.md): its
// pose, a twist held for one frame, and the joints' state and limits (robot.model: the MuJoCo
// robot models of robot/robot_model.h, or the ray-cast plant's exact free camera).
#pragma once
#include <Eigen/Geometry>

#include "core/pose.h"
#include "robot/frame_motion.h"

namespace pmvs {

class PlantCarrier {
 public:
  virtual ~PlantCarrier() = default;

  // world_T_camera, the CV camera frame (x right, y down, z forward).
  virtual Eigen::Isometry3d CameraPose() const = 0;
  // Puts the camera at world_T_camera, at rest. Throws InputError when it is out of reach.
  virtual void PlaceCamera(const Eigen::Isometry3d& world_T_camera) = 0;
  // Holds the camera twist v_c for one frame of dt seconds and advances the simulated time;
  // how the camera moved, a joint held at its limit (FrameMotion::joint_limit).
  virtual FrameMotion Move(const Vector6d& v_c, double dt) = 0;
  // The measure of motion the convergence test compares with servo.still_velocity.
  virtual double Speed() const = 0;
  // Joint positions and velocities for log.csv; NaN when the carrier has no joints.
  virtual Vector6d JointPositions() const = 0;
  virtual Vector6d JointVelocities() const = 0;
};

}  // namespace pmvs
