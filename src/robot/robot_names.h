// The values of robot.model (docs/robot_models.md), without MuJoCo: the registered robot models
// of robot_list.inc (robot_model.h), then raycast.
#pragma once
#include <string>
#include <vector>

namespace pmvs {

// robot.model raycast: no MuJoCo robot, but the ray-cast plant (plant/raycast_plant.h), a free
// camera in front of the textured plane alone, without GL.
constexpr const char* kRaycastModel = "raycast";
// robot.model's allowed values: the registered names, in registry order, then raycast.
std::vector<std::string> RobotModelNames();

}  // namespace pmvs
