#include "plant/mujoco_plant.h"

#include <cmath>
#include <set>

#include "core/error.h"
#include "render/gl_context.h"
#include "robot/camera_pose.h"
#include "robot/world_scene.h"
#include "scenario/scenario_poses.h"

namespace pmvs {

Eigen::Isometry3d ServoWorld::CameraPose() const { return robot->CameraPose(); }

Eigen::Isometry3d ServoWorld::TargetInCamera() const {
  return CameraPose().inverse() * world_T_target;
}

GrayImage ServoWorld::RenderGray() const { return renderer->RenderGray(d(), scene.camera_id); }

void ServoWorld::PlaceCamera(const Eigen::Isometry3d& world_T_camera) {
  robot->Place(world_T_camera);
}

SceneOptions SceneOptionsOf(const Scenario& s) {
  SceneOptions so;
  so.scene_path = s.scene;
  so.texture_path = s.texture;
  so.target_width = s.target.size_m;
  so.target_shape = s.target.shape;
  // target.pose is the physical body's pose (its face up by default: z out of the face).
  so.target_pose = TargetWorldPose(s);
  so.offwidth = s.camera.width;
  so.offheight = s.camera.height;
  so.robot_mjcf = FindRobotModel(s.robot.model).mjcf;
  return so;
}

std::unique_ptr<ServoWorld> CreateServoWorld(const Scenario& s) {
  auto w = std::make_unique<ServoWorld>();
  SceneOptions so = SceneOptionsOf(s);
  so.msaa = s.camera.msaa;
  const RobotModelInfo& robot = FindRobotModel(s.robot.model);
  w->scene = LoadScene(so);
  mjModel* m = w->m();
  m->cam_fovy[w->scene.camera_id] = s.camera.fovy_deg;
  m->opt.timestep = s.physics.timestep;
  w->robot = robot.make(m, w->d(), w->scene.site_id, s.robot, s.physics);
  w->world_T_target = BodyToCvTarget(TargetWorldPose(s));
  RenderOptions ro;
  ro.width = s.camera.width;
  ro.height = s.camera.height;
  ro.msaa = s.camera.msaa;
  ro.backend = ResolveGlBackend(s.camera.gl);
  try {
    w->renderer = std::make_unique<Renderer>(m, ro);
  } catch (const InputError& e) {
    // The renderer knows the texture by its MJCF name only: name the file too.
    const std::string msg = e.what();
    if (msg.rfind("texture target_tex ", 0) == 0) throw InputError(s.texture + ": " + msg);
    throw;
  }
  w->k = w->renderer->intrinsics(w->scene.camera_id);
  w->perturbed.m = m;
  w->perturbed.d = w->d();
  Renderer* renderer = w->renderer.get();
  w->perturbed.upload = [renderer](int id) { renderer->UploadTexture(id); };
  mj_forward(m, w->d());
  return w;
}

namespace {

class MujocoPlant : public ServoPlant {
 public:
  // The model as built (scene, camera, robot model), before any perturbation edits it: Reset
  // copies it back.
  MujocoPlant(const Scenario& s)
      : w_(CreateServoWorld(s)),
        built_(mj_copyModel(nullptr, w_->m())),
        shape_(s.target.shape),
        fovy_deg_(s.camera.fovy_deg),
        aspect_(static_cast<double>(s.camera.width) / s.camera.height) {
    overview_ = mj_name2id(w_->m(), mjOBJ_CAMERA, "overview");
    // A world without an overview of its own has the one the loader aimed (robot/world_scene.h).
    if (overview_ < 0) overview_ = mj_name2id(w_->m(), mjOBJ_CAMERA, "pmvs_overview");
    // The texture uploads of the perturbations, remembered for Reset.
    Renderer* renderer = w_->renderer.get();
    std::set<int>* edited = &edited_textures_;
    w_->perturbed.upload = [renderer, edited](int id) {
      renderer->UploadTexture(id);
      edited->insert(id);
    };
  }

  // The camera (plant/camera.h): MuJoCo's renderer.
  const Intrinsics& intrinsics() const override { return w_->k; }
  GrayImage RenderGray() override { return w_->RenderGray(); }
  RgbImage RenderRgb() override { return w_->renderer->RenderRgb(w_->d(), w_->scene.camera_id); }
  void RenderGrayDepth(GrayImage* gray, DepthImage* depth) override {
    w_->renderer->RenderGrayDepth(w_->d(), w_->scene.camera_id, gray, depth);
  }
  bool HasOverview() const override { return overview_ >= 0; }
  RgbImage RenderOverview() override { return w_->renderer->RenderRgb(w_->d(), overview_); }
  std::string RendererDescription() const override { return w_->renderer->gl().description(); }

  // The carrier (plant/carrier.h): the robot model of robot.model.
  Eigen::Isometry3d CameraPose() const override { return w_->CameraPose(); }
  void PlaceCamera(const Eigen::Isometry3d& world_T_camera) override {
    w_->PlaceCamera(world_T_camera);
  }
  FrameMotion Move(const Vector6d& v_c, double dt) override { return w_->robot->Move(v_c, dt); }
  double Speed() const override { return w_->robot->Speed(); }
  Vector6d JointPositions() const override { return w_->robot->JointPositions(); }
  Vector6d JointVelocities() const override { return w_->robot->JointVelocities(); }

  // The world (plant/world.h): the MuJoCo model and data, which the perturbations edit.
  const Eigen::Isometry3d& world_T_target() const override { return w_->world_T_target; }
  double SurfaceDistance(const Eigen::Isometry3d& camera_T_target) const override {
    if (w_->scene.world) {  // the nearest geometry in view (robot/world_scene.h)
      return NearestInView(w_->m(), w_->d(), w_->CameraPose(), fovy_deg_, aspect_,
                           RobotRootBody(w_->m(), w_->scene.site_id));
    }
    if (shape_.kind == TargetShapeKind::kPlane) return ServoPlant::SurfaceDistance(camera_T_target);
    const Eigen::Vector3d o = camera_T_target.inverse().translation();  // CV target frame
    return SurfaceOffset(shape_, w_->scene.target_width, w_->scene.target_height,
                         Eigen::Vector3d(o.x(), -o.y(), -o.z()));  // in the body frame
  }
  double time() const override { return w_->d()->time; }
  void Reset() override {
    mj_copyModel(w_->m(), built_.get());
    for (int id : edited_textures_) w_->renderer->UploadTexture(id);
    edited_textures_.clear();
    mj_resetData(w_->m(), w_->d());
    mj_forward(w_->m(), w_->d());
  }
  std::unique_ptr<PerturbationEngine> MakePerturbations(const Scenario& s) override {
    return MakePerturbationEngine(s.perturbations, PerturbationContextOf(s), &w_->perturbed);
  }
  void ApplyTeachPerturbations(PerturbationEngine& e) override { e.ApplyTeach(&w_->perturbed); }
  void ApplyWorldPerturbations(PerturbationEngine& e) override {
    e.ApplyWorld(&w_->perturbed, w_->d()->time);
  }

 private:
  std::unique_ptr<ServoWorld> w_;
  ModelPtr built_;
  TargetShape shape_;  // target.shape
  double fovy_deg_, aspect_;  // the view that a world's SurfaceDistance probes
  std::set<int> edited_textures_;  // textures a perturbation changed since the last reset
  int overview_ = -1;
};

}  // namespace

std::unique_ptr<ServoPlant> MakeMujocoPlant(const Scenario& s) {
  return std::make_unique<MujocoPlant>(s);
}

}  // namespace pmvs
