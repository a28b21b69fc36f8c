// What the servo loop drives (docs/architecture.md, "The plant"): a camera that looks at a
// textured planar target, renders what it sees, and moves by a camera twist held over one frame.
// RunServo, the recorder and the stop policy see this interface and nothing else. The plants:
//   MuJoCo (plant/mujoco_plant.h)  robot.model gantry or free_camera: the MJCF scene, rendered off
//                                 screen with OSMesa or EGL, the robot moved by MuJoCo;
//   ray-cast (plant/raycast_plant.h) robot.model raycast: the textured plane alone, ray-cast on the
//                                 CPU (core/plane_raster.h), the camera moved exactly by the twist;
//                                 no MuJoCo model and no GL (an idealised renderer: no lights,
//                                 shading or anti-aliasing beyond supersampling).
#pragma once
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "core/image.h"
#include "core/intrinsics.h"
#include "core/pose.h"
#include "perturb/perturbation_engine.h"
#include "robot/robot_model.h"
#include "scenario/scenario.h"

namespace pmvs {

class ServoPlant {
 public:
  virtual ~ServoPlant() = default;

  // The rendered camera's true intrinsics.
  virtual const Intrinsics& intrinsics() const = 0;
  // world_T_target, the CV target frame (scenarios/README.md: x along the texture's columns, y
  // down its rows, z into the target).
  virtual const Eigen::Isometry3d& world_T_target() const = 0;
  // world_T_camera, the CV camera frame (x right, y down, z forward).
  virtual Eigen::Isometry3d CameraPose() const = 0;
  // camera_T_target now: the true pose the testbed judges the run by.
  Eigen::Isometry3d TargetInCamera() const { return CameraPose().inverse() * world_T_target(); }
  // Puts the camera at world_T_camera, at rest. Throws InputError when it is out of reach.
  virtual void PlaceCamera(const Eigen::Isometry3d& world_T_camera) = 0;
  // The camera image, gray 0..255, row 0 at the top; and in colour (the ray-cast plant's is its
  // gray image on three channels).
  virtual GrayImage RenderGray() = 0;
  virtual RgbImage RenderRgb() = 0;
  // The camera image and, from the same render, its metric depth (docs/architecture.md, "Depth"):
  // Z in metres along the optical axis at each pixel centre, 0 where nothing is seen (the MuJoCo
  // plants: MuJoCo's depth buffer converted with the model's znear and zfar, the far plane
  // reading 0; the ray-cast plant: the plane's analytic depth). *gray is what RenderGray gives.
  virtual void RenderGrayDepth(GrayImage* gray, DepthImage* depth) = 0;
  // Holds the camera twist v_c for one frame of dt seconds and advances the simulated time.
  virtual FrameMotion Move(const Vector6d& v_c, double dt) = 0;
  // The measure of motion the convergence test compares with servo.still_velocity.
  virtual double Speed() const = 0;
  // Joint positions and velocities for log.csv; NaN when the plant has no joints.
  virtual Vector6d JointPositions() const = 0;
  virtual Vector6d JointVelocities() const = 0;
  // Simulated time, seconds.
  virtual double time() const = 0;
  // Back to the state construction left, for the next run in the same world
  // (ServoSession::Reset): simulated time 0, at rest, every edit of the world undone (the MuJoCo
  // plant: the model as built, mj_resetData and mj_forward, textures re-uploaded where a
  // perturbation changed them; the GL context is kept).
  virtual void Reset() = 0;

  // The scenario's perturbations on this plant: the engine, and its world-side hooks applied to
  // what this plant simulates (lights, materials, occluders need the MuJoCo world; the ray-cast
  // plant refuses them with an InputError naming the key).
  virtual std::unique_ptr<PerturbationEngine> MakePerturbations(const Scenario& s) = 0;
  virtual void ApplyTeachPerturbations(PerturbationEngine& e) = 0;
  virtual void ApplyWorldPerturbations(PerturbationEngine& e) = 0;

  // --video: the external view, or false when the plant has none (then nothing is written).
  virtual bool HasOverview() const { return false; }
  virtual RgbImage RenderOverview() { return RgbImage(); }
  // What renders, for summary.json ("gl").
  virtual std::string RendererDescription() const = 0;
};

using PlantFactory = std::unique_ptr<ServoPlant> (*)(const Scenario& s);

struct PlantInfo {
  std::string name;
  PlantFactory make;
  std::string models;  // the robot.model it serves; "robot_list.inc": every registered robot model
  bool threads;        // its runs may step on threads of their own
  std::string description;
};

// The plants of plant_list.inc.
const std::vector<PlantInfo>& PlantRegistry();
// The plant that serves robot.model. Throws InputError naming robot.model and the models.
const PlantInfo& PlantFor(const std::string& robot_model);
// The plant of robot.model, from the registry. Throws InputError or SetupError (nothing is
// written then).
std::unique_ptr<ServoPlant> MakeServoPlant(const Scenario& s);

}  // namespace pmvs
