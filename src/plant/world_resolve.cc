#include "plant/world_resolve.h"

#include <cmath>
#include <sstream>

#include "core/error.h"
#include "plant/mujoco_plant.h"
#include "robot/robot_names.h"
#include "robot/world_scene.h"
#include "scenario/scenario_poses.h"

namespace pmvs {

Scenario ResolveWorld(const Scenario& s) {
  if (!IsWorldFile(s.scene)) return s;
  if (s.robot.model == kRaycastModel)
    throw InputError(s.scene + ": robot.model raycast renders the plane scene only, not a world");
  const Scene scene = LoadScene(SceneOptionsOf(s));
  const mjModel* m = scene.model.get();
  const mjData* d = scene.data.get();
  const int robot = RobotRootBody(m, scene.site_id);
  const Eigen::Isometry3d w_T_des = *scene.desired_camera;
  const double aspect = static_cast<double>(s.camera.width) / s.camera.height;
  if (InsideGeometry(m, d, w_T_des.translation(), robot))
    throw InputError(s.scene + ": desired_camera is inside the world's geometry");
  const double z = RayDistance(m, d, w_T_des.translation(), w_T_des.linear().col(2), robot);
  if (!(z > 0))
    throw InputError(s.scene + ": desired_camera's optical axis meets no geometry");
  if (!TextureInView(m, d, w_T_des, s.camera.fovy_deg, aspect, robot))
    throw InputError(s.scene + ": desired_camera's view holds no textured geometry");

  const float* head = m->vis.headlight.ambient;
  const float* diffuse = m->vis.headlight.diffuse;
  if (m->nlight == 0 && head[0] + head[1] + head[2] + diffuse[0] + diffuse[1] + diffuse[2] == 0)
    throw InputError(s.scene + ": the world has no light (add a <light>, or a <visual><headlight>)");

  Scenario r = s;
  r.desired.depth_m = z;
  // world_T_target (CV frame) = world_T_desired * desired_T_target; the body frame is its flip.
  const Eigen::Isometry3d body = BodyToCvTarget(w_T_des * DesiredTargetPose(r));
  r.target.position_m = body.translation();
  const Eigen::Matrix3d& R = body.linear();
  r.target.rotation_deg = AnglesXYZ(R) * (180.0 / M_PI);
  if (std::abs(R(0, 2)) > 1 - 1e-9) {
    // Gimbal lock of R = Rx Ry Rz (the target's normal along the world's x: a camera looking
    // horizontally along x): ry = +-90 deg, and rx alone takes the turn, R(2,1) = sin rx,
    // R(1,1) = cos rx.
    r.target.rotation_deg = Eigen::Vector3d(std::atan2(R(2, 1), R(1, 1)),
                                            std::copysign(M_PI / 2, R(0, 2)), 0) *
                            (180.0 / M_PI);
  }
  if (!DesiredCameraWorldPose(r).isApprox(w_T_des, 1e-9))
    throw SetupError(s.scene + ": the target frame does not give desired_camera's pose back");

  const Eigen::Isometry3d w_T_init = InitialCameraWorldPose(r);
  if (InsideGeometry(m, d, w_T_init.translation(), robot))
    throw InputError(s.scene + ": the initial camera is inside the world's geometry");
  const double near = NearestInView(m, d, w_T_init, s.camera.fovy_deg, aspect, robot);
  if (near < s.servo.stop.min_plane_distance_m) {
    std::ostringstream msg;
    msg << s.scene << ": the initial camera is " << near * 1e3
        << " mm from the world's geometry, nearer than servo.stop.min_plane_distance_m";
    throw InputError(msg.str());
  }
  return r;
}

}  // namespace pmvs
