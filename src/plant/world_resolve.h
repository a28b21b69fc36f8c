// A scenario on a world (robot/world_scene.h, docs/3d_scenes.md "Any MJCF world"): the desired
// pose comes from the world's desired_camera, and the target frame of the pose convention
// (scenarios/README.md) is where its optical axis meets the world. Every plant, pose and depth
// model downstream then reads the scenario as on the plane scene.
#pragma once
#include "scenario/scenario.h"

namespace pmvs {

// The scenario itself for a pmvs scene. For a world: desired.depth_m becomes Z*, the distance
// from desired_camera along its optical axis to the first geometry; target.position_m and
// target.rotation_deg become the pose of the target frame there (turned about the axis by
// desired.rotation_deg), so that the desired pose is desired_camera's. Throws InputError, naming
// the scene file, for a world whose desired camera is missing, inside a geom, or sees no geometry on its axis or
// no texture in its view, or whose initial camera is inside a geom or nearer to the geometry in
// its view than servo.stop.min_plane_distance_m; and for robot.model raycast, which renders the
// plane only.
Scenario ResolveWorld(const Scenario& s);

}  // namespace pmvs
