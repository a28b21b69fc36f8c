// What the servo loop drives (docs/architecture.md, "The plant"): a camera that looks at a
// textured planar target, renders what it sees, and moves by a camera twist held over one frame.
// ServoPlant joins three interfaces, one per concern, so that a caller can take the narrowest:
//   PlantCamera  (plant/camera.h)   renders (gray, colour, gray and depth), the intrinsics, the
//                                   overview for --video, what renders;
//   PlantCarrier (plant/carrier.h)  the camera's pose, PlaceCamera, a twist held for one frame
//                                   (Move), the speed, the joints;
//   PlantWorld   (plant/world.h)    the target's pose, the simulated time, Reset, and the
//                                   perturbation hooks.
// The loop (src/loop) sees these and the registry below, and no MuJoCo header. The plants:
//   MuJoCo (plant/mujoco_plant.h)  robot.model gantry or free_camera: the MJCF scene, rendered
//                                  off screen with OSMesa or EGL, the robot moved by MuJoCo;
//   ray-cast (plant/raycast_plant.h) robot.model raycast: the textured plane alone, ray-cast on
//                                  the CPU (core/plane_raster.h), the camera moved exactly by the
//                                  twist; no MuJoCo model and no GL (an idealised renderer: no
//                                  lights, shading or anti-aliasing beyond supersampling).
#pragma once
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "plant/camera.h"
#include "plant/carrier.h"
#include "plant/world.h"
#include "scenario/scenario.h"

namespace pmvs {

class ServoPlant : public PlantCamera, public PlantCarrier, public PlantWorld {
 public:
  // camera_T_target now: the true pose the testbed judges the run by.
  Eigen::Isometry3d TargetInCamera() const { return CameraPose().inverse() * world_T_target(); }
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
