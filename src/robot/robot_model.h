// What carries the camera in the MuJoCo world (scenario key robot.model; docs/robot_models.md).
// The MuJoCo plant (plant/mujoco_plant.h) carries its camera with this interface: place the
// camera, then per camera frame hold a camera twist for one frame period and report how the
// camera actually moved. Models are listed in robot/robot_list.inc;
// adding one is one file, one line there and one test.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <mujoco/mujoco.h>

#include "core/pose.h"
#include "robot/frame_motion.h"
#include "robot/robot_config.h"
#include "robot/robot_names.h"

namespace pmvs {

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
// Throws InputError naming robot.model and the registered models.
const RobotModelInfo& FindRobotModel(const std::string& name);

}  // namespace pmvs
