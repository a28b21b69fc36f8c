#include "plant/mujoco_probe.h"

#include "perturb/perturbation_engine.h"
#include "perturb/perturbed_world.h"
#include "plant/mujoco_plant.h"
#include "robot/robot_model.h"
#include "plant/world_resolve.h"
#include "robot/scene_loader.h"
#include "robot/world_scene.h"
#include "scenario/scenario_poses.h"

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

std::vector<double> ProbeWorld(const Scenario& s) {
  const Scenario r = ResolveWorld(s);
  const Scene scene = LoadSceneOnly(r);
  const mjModel* m = scene.model.get();
  const mjData* d = scene.data.get();
  std::vector<double> out = {r.desired.depth_m, m->vis.map.znear * m->stat.extent,
                             m->vis.map.zfar * m->stat.extent};
  for (int i = 0; i < 3; ++i) out.push_back(r.target.position_m[i]);
  for (int i = 0; i < 3; ++i) out.push_back(r.target.rotation_deg[i]);
  for (int g = 0; g < m->ngeom; ++g) {
    out.push_back(m->geom_type[g]);
    out.push_back(m->geom_matid[g]);
    for (int i = 0; i < 3; ++i) out.push_back(m->geom_size[3 * g + i]);
    for (int i = 0; i < 3; ++i) out.push_back(m->geom_pos[3 * g + i]);
  }
  out.insert(out.end(), m->mesh_vert, m->mesh_vert + 3 * m->nmeshvert);
  out.insert(out.end(), m->mesh_texcoord, m->mesh_texcoord + 2 * m->nmeshtexvert);
  std::uint64_t texture = 0;
  for (int i = 0; i < m->ntexdata; ++i) texture = texture * 31 + m->tex_rgb[i];
  out.push_back(static_cast<double>(texture % (1ull << 52)));
  const int cam = mj_name2id(m, mjOBJ_CAMERA, "pmvs_overview");
  if (cam >= 0) out.insert(out.end(), m->cam_pos + 3 * cam, m->cam_pos + 3 * cam + 3);
  const int robot = RobotRootBody(m, scene.site_id);
  const double aspect = static_cast<double>(r.camera.width) / r.camera.height;
  for (const Eigen::Isometry3d& pose : {DesiredCameraWorldPose(r), InitialCameraWorldPose(r)})
    out.push_back(NearestInView(m, d, pose, r.camera.fovy_deg, aspect, robot));
  return out;
}

}  // namespace pmvs
