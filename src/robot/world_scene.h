// A world: any MJCF file without pmvs's target (docs/3d_scenes.md, "Any MJCF world"). pmvs adds
// the robot of robot.model and the occluder slots to it, and the world marks the desired camera
// pose with a camera or site named desired_camera. This file holds what the scene loader and the
// plants need to know of such a world: how it is composed, where the desired camera is, and how
// far the camera is from the world's geometry (MuJoCo's ray casts, mj_ray).
#pragma once
#include <optional>
#include <string>

#include <Eigen/Geometry>
#include <mujoco/mujoco.h>

#include "robot/world_file.h"

namespace pmvs {

// The MJCF text that composes the world `world_file` (a name in the model's folder) with the
// robot model's file and the occluder slots, each included under the given name (world_file
// escaped as the text of an XML attribute; the other two are pmvs's own names).
std::string WorldWrapper(const std::string& robot_name, const std::string& slots_name,
                         const std::string& world_file);

// world_T_camera (CV camera frame: x right, y down, z forward) of the camera or site named
// desired_camera, read as a MuJoCo camera (looking along its -z axis, +y up); nullopt when the
// model has neither. Needs mj_forward to have run.
std::optional<Eigen::Isometry3d> DesiredCameraPose(const mjModel* m, const mjData* d);

// The nearest hit of the ray from `origin` along the unit `direction` (world frame) with the
// world's geometry, as rendered (geom groups 0 to 2), ignoring the geoms of body `exclude` and of
// its descendants (the robot's moving part) and the occluder slots; -1 when it hits nothing. `geom` receives the geom hit (-1 for none).
double RayDistance(const mjModel* m, const mjData* d, const Eigen::Vector3d& origin,
                   const Eigen::Vector3d& direction, int exclude, int* geom = nullptr);

// The nearest geometry along a 5 x 5 grid of rays spread over the view of a camera at
// world_T_camera (CV frame) with vertical field of view fovy_deg and width/height `aspect`;
// infinity when no ray hits. What the stop rule plane_crossed reads in a world.
double NearestInView(const mjModel* m, const mjData* d, const Eigen::Isometry3d& world_T_camera,
                     double fovy_deg, double aspect, int exclude);

// Whether a camera at `origin` is enclosed by one geom: each of the 26 rays along the axes,
// face and space diagonals hits the same geom (the inside of a convex geom, or of a closed mesh
// seen from inside).
bool InsideGeometry(const mjModel* m, const mjData* d, const Eigen::Vector3d& origin, int exclude);

// Whether a ray of the desired view's 5 x 5 grid meets a geom whose material has a texture.
bool TextureInView(const mjModel* m, const mjData* d, const Eigen::Isometry3d& world_T_camera,
                   double fovy_deg, double aspect, int exclude);

// Aims the world's camera pmvs_overview (models/world_slots.xml) at the point where the desired
// camera's optical axis meets the world, from 2.5 times that distance, up and back from the
// desired camera by 40 degrees; nothing when the world has no such point.
void AimOverview(mjModel* m, const mjData* d, const Eigen::Isometry3d& world_T_desired, int exclude);

// The robot's root body: the body that carries `site` whose parent is the world (the free
// camera's rig, the gantry's x carriage); what the ray casts above exclude. The gantry's fixed
// portal (posts and rails, world geoms 2.5 m out) is not excluded: a world seen past it sees it.
int RobotRootBody(const mjModel* m, int site);

}  // namespace pmvs
