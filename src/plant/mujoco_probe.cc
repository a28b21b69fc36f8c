#include "plant/mujoco_probe.h"

#include "perturb/perturbation_engine.h"
#include "perturb/perturbed_world.h"
#include "plant/mujoco_plant.h"
#include "robot/robot_model.h"
#include "robot/scene_loader.h"

namespace pmvs {
namespace {

// The scene as the MuJoCo plant loads it, with robot.model's robot and the physics timestep.
Scene LoadSceneOnly(const Scenario& s) {
  SceneOptions so = SceneOptionsOf(s);
  Scene scene = LoadScene(so);
  scene.model->opt.timestep = s.physics.timestep;
  return scene;
}

class MujocoCarrier : public PlantCarrier {
 public:
  explicit MujocoCarrier(const Scenario& s) : scene_(LoadSceneOnly(s)) {
    robot_ = FindRobotModel(s.robot.model)
                 .make(scene_.model.get(), scene_.data.get(), scene_.site_id, s.robot, s.physics);
  }
  Eigen::Isometry3d CameraPose() const override { return robot_->CameraPose(); }
  void PlaceCamera(const Eigen::Isometry3d& world_T_camera) override {
    robot_->Place(world_T_camera);
  }
  FrameMotion Move(const Vector6d& v_c, double dt) override { return robot_->Move(v_c, dt); }
  double Speed() const override { return robot_->Speed(); }
  Vector6d JointPositions() const override { return robot_->JointPositions(); }
  Vector6d JointVelocities() const override { return robot_->JointVelocities(); }

 private:
  Scene scene_;
  std::unique_ptr<RobotModel> robot_;
};

WorldPerturbationState StateOf(const mjModel* m, const mjData* d) {
  WorldPerturbationState st;
  for (int i = 0; i < 3 * m->nlight; ++i) {
    for (double x : {double(m->light_diffuse[i]), double(m->light_ambient[i]),
                     double(m->light_specular[i]), d->light_xdir[i], d->light_xpos[i]}) {
      st.values.push_back(x);
    }
  }
  for (int i = 0; i < 3 * m->nmocap; ++i) st.values.push_back(d->mocap_pos[i]);
  for (int i = 0; i < m->nmat; ++i) {
    st.values.push_back(m->mat_specular[i]);
    st.values.push_back(m->mat_shininess[i]);
  }
  for (int i = 0; i < m->ntexdata; ++i) st.texture = st.texture * 31 + m->tex_rgb[i];
  return st;
}

}  // namespace

std::unique_ptr<PlantCarrier> MakeMujocoCarrier(const Scenario& s) {
  return std::make_unique<MujocoCarrier>(s);
}

std::vector<WorldPerturbationState> TraceWorldPerturbations(const Scenario& s,
                                                            const std::vector<double>& times) {
  Scene scene = LoadSceneOnly(s);
  PerturbedWorld world;
  world.m = scene.model.get();
  world.d = scene.data.get();
  std::unique_ptr<PerturbationEngine> e =
      MakePerturbationEngine(s.perturbations, PerturbationContextOf(s), &world);
  std::vector<WorldPerturbationState> trace;
  e->ApplyTeach(&world);
  mj_forward(world.m, world.d);
  trace.push_back(StateOf(world.m, world.d));
  for (double t : times) {
    e->ApplyWorld(&world, t);
    mj_forward(world.m, world.d);
    trace.push_back(StateOf(world.m, world.d));
  }
  return trace;
}

}  // namespace pmvs
