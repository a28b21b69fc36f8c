// What carries the camera (scenario key robot.model; docs/robot_models.md). The run loop only
// sees this interface: place the camera, then per camera frame hold a camera twist for one frame
// period and report how the camera actually moved. Models are listed in robot/robot_list.inc;
// adding one is one file, one line there and one test.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <mujoco/mujoco.h>

#include "core/pose.h"
#include "robot/robot_config.h"

namespace pmvs {

// How the camera moved over one frame, against what it was asked.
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

class RobotModel {
 public:
  virtual ~RobotModel() = default;
  // world_T_camera in the CV camera frame (x right, y down, z forward), from the site
  // "optical_center".
  Eigen::Isometry3d CameraPose() const;
  // Puts the camera at world_T_camera, at rest. Throws InputError when the pose is out of reach.
  virtual void Place(const Eigen::Isometry3d& world_T_camera) = 0;
  // Holds the camera twist v_c (CV camera frame) for one camera frame of `dt` seconds and
  // advances the simulation time by dt.
  virtual FrameMotion Move(const Vector6d& v_c, double dt) = 0;
  // The measure of motion the convergence test compares with servo.still_velocity.
  virtual double Speed() const = 0;
  // Joint positions and velocities for log.csv; NaN when the model has no joints.
  virtual Vector6d JointPositions() const = 0;
  virtual Vector6d JointVelocities() const = 0;

 protected:
  RobotModel(mjModel* m, mjData* d, int site_id) : m_(m), d_(d), site_id_(site_id) {}
  // The relative tracking error of a frame that moved from T0 to T1 while holding v_c.
  FrameMotion Measure(const Eigen::Isometry3d& T0, const Vector6d& v_c, double dt) const;
  mjModel* m_;
  mjData* d_;
  int site_id_;
};

using RobotFactory = std::unique_ptr<RobotModel> (*)(mjModel* m, mjData* d, int site_id,
                                                     const RobotConfig& robot,
                                                     const PhysicsConfig& physics);

struct RobotModelInfo {
  std::string name;
  RobotFactory make;
  std::string mjcf;  // models/ file that stands in for gantry.xml in a scene
  std::string description;
};

const std::vector<RobotModelInfo>& RobotModelRegistry();
// robot.model raycast: no MuJoCo robot, but the ray-cast plant of the servo loop
// (plant/raycast_plant.h), a free camera in front of the textured plane alone, without GL.
constexpr const char* kRaycastModel = "raycast";
// robot.model's allowed values: the registered names, in registry order, then raycast.
std::vector<std::string> RobotModelNames();
// Throws InputError naming robot.model and the registered models.
const RobotModelInfo& FindRobotModel(const std::string& name);

}  // namespace pmvs
