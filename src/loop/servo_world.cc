#include "loop/servo_world.h"

#include <cmath>

#include "core/error.h"
#include "render/gl_context.h"
#include "robot/camera_pose.h"
#include "scenario/scenario_poses.h"

namespace pmvs {

Eigen::Isometry3d BodyToCvTarget(const Eigen::Isometry3d& world_T_body) {
  Eigen::Isometry3d flip = Eigen::Isometry3d::Identity();
  flip.linear() = Eigen::Vector3d(1, -1, -1).asDiagonal();
  return world_T_body * flip;
}

Eigen::Isometry3d ServoWorld::CameraPose() const { return robot->CameraPose(); }

Eigen::Isometry3d ServoWorld::TargetInCamera() const {
  return CameraPose().inverse() * world_T_target;
}

GrayImage ServoWorld::RenderGray() const { return renderer->RenderGray(d(), scene.camera_id); }

void ServoWorld::PlaceCamera(const Eigen::Isometry3d& world_T_camera) {
  robot->Place(world_T_camera);
}

std::unique_ptr<ServoWorld> CreateServoWorld(const Scenario& s) {
  auto w = std::make_unique<ServoWorld>();
  SceneOptions so;
  so.scene_path = s.scene;
  so.texture_path = s.texture;
  so.target_width = s.target.size_m;
  // target.pose is the physical body's pose (its face up by default: z out of the face).
  so.target_pose = TargetWorldPose(s);
  so.msaa = s.camera.msaa;
  so.offwidth = s.camera.width;
  so.offheight = s.camera.height;
  const RobotModelInfo& robot = FindRobotModel(s.robot.model);
  so.robot_mjcf = robot.mjcf;
  w->scene = LoadScene(so);
  mjModel* m = w->m();
  m->cam_fovy[w->scene.camera_id] = s.camera.fovy_deg;
  m->opt.timestep = s.physics.timestep;
  w->robot = robot.make(m, w->d(), w->scene.site_id, s);
  w->world_T_target = BodyToCvTarget(TargetWorldPose(s));
  RenderOptions ro;
  ro.width = s.camera.width;
  ro.height = s.camera.height;
  ro.msaa = s.camera.msaa;
  ro.backend = ResolveGlBackend(s.camera.gl);
  w->renderer = std::make_unique<Renderer>(m, ro);
  w->k = w->renderer->intrinsics(w->scene.camera_id);
  mj_forward(m, w->d());
  return w;
}

}  // namespace pmvs
