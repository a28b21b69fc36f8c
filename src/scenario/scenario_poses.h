// The desired and initial camera poses of a scenario (the pose convention of scenarios/README.md).
//
// Target frame: origin at the centre of the textured face, x along the texture's columns (to the
// right in the texture image), y along its rows (downwards in the texture image), z = x cross y,
// pointing away from the camera side (into the target). A camera at the desired pose with
// desired.rotation_deg = 0 therefore sees the texture upright and centred, with R* = I and
// t* = (0, 0, Z*): camera and target axes coincide up to the translation along z.
#pragma once
#include <Eigen/Geometry>

#include "scenario/scenario.h"

namespace pmvs {

// camera_T_target at the desired pose: R* = Rz(desired.rotation_deg), t* = (0, 0, Z*). The
// camera is parallel to the target, target centre on the optical axis at depth Z*; the texture
// appears turned by +rotation_deg about the optical axis (clockwise on screen, as y points down).
Eigen::Isometry3d DesiredTargetPose(const Scenario& s);

// camera_T_target at the initial pose: (R(dR) R*, t* + dT), R(dR) = Rx Ry Rz (ViSP's
// moment-servoing example; docs/domain.md, "Poses of a scenario"). The target turns about its own
// origin, so it stays near the centre of view.
Eigen::Isometry3d InitialTargetPose(const Scenario& s);

// world_T_target from target.pose: the MJCF body's pose (y up, z out of the textured face).
Eigen::Isometry3d TargetWorldPose(const Scenario& s);

// The CV target frame above from the MJCF body frame (and back: the flip diag(1, -1, -1) is its
// own inverse).
Eigen::Isometry3d BodyToCvTarget(const Eigen::Isometry3d& world_T_body);

// world_T_camera for the desired and initial cameras (computer-vision camera frame: x right,
// y down, z forward): world_T_target * (camera_T_target)^-1, world_T_target the CV target frame
// (BodyToCvTarget of TargetWorldPose), as the plants place the camera.
Eigen::Isometry3d DesiredCameraWorldPose(const Scenario& s);
Eigen::Isometry3d InitialCameraWorldPose(const Scenario& s);

}  // namespace pmvs
