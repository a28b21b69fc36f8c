// The MuJoCo plant (plant/servo_plant.h): the scene (gantry or free camera, camera, textured
// target), its renderer, and the robot model of robot.model. The target frame used here is the CV
// one of scenarios/README.md (x along texture columns, y down the rows, z into the target); the
// MJCF body's frame has y up and z out of the face, so world_T_target = world_T_body *
// diag(1,-1,-1).
#pragma once
#include <memory>

#include "core/intrinsics.h"
#include "perturb/perturbed_world.h"
#include "plant/servo_plant.h"
#include "render/renderer.h"
#include "robot/robot_model.h"
#include "robot/scene_loader.h"
#include "scenario/scenario.h"
#include "scenario/scenario_poses.h"

namespace pmvs {

// The simulated world of one run: what the MuJoCo plant drives, and what the tests that need the
// MuJoCo model itself (perturbation mechanisms, robot models) build directly.
struct ServoWorld {
  Scene scene;
  std::unique_ptr<Renderer> renderer;
  std::unique_ptr<RobotModel> robot;  // robot.model
  Eigen::Isometry3d world_T_target = Eigen::Isometry3d::Identity();  // CV target frame
  Intrinsics k;  // the true intrinsics of the rendered camera
  // What the perturbations act on: m(), d(), and texture edits uploaded to the renderer.
  PerturbedWorld perturbed;

  mjModel* m() const { return scene.model.get(); }
  mjData* d() const { return scene.data.get(); }
  // world_T_camera (CV camera frame) from the optical-centre site.
  Eigen::Isometry3d CameraPose() const;
  // camera_T_target now.
  Eigen::Isometry3d TargetInCamera() const;
  GrayImage RenderGray() const;
  // Moves the robot so that the camera is at world_T_camera, at rest.
  void PlaceCamera(const Eigen::Isometry3d& world_T_camera);
};

// The scene's loading options of a scenario: scene, texture, target size, shape and pose, the
// largest render size, robot.model's MJCF (no MSAA: CreateServoWorld sets camera.msaa).
SceneOptions SceneOptionsOf(const Scenario& s);

// Loads the scene with the scenario's robot model, texture, target size and pose, sets the
// camera's fovy and the physics timestep, makes the robot model and starts the renderer. Throws
// InputError or SetupError.
std::unique_ptr<ServoWorld> CreateServoWorld(const Scenario& s);

// The plant over a world (robot.model gantry or free_camera).
std::unique_ptr<ServoPlant> MakeMujocoPlant(const Scenario& s);

}  // namespace pmvs
