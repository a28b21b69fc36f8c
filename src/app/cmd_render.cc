// pmvs render SCENARIO_OR_SCENE [--initial] [--joints q1..q6 | --camera-pose x y z rx ry rz]
//   --out IMG.png [--depth DEPTH.png]: one rendered camera image (README, "pmvs render"), and its
//   metric depth from the same render as 16-bit PNG in millimetres (docs/outputs.md).
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "app/command.h"
#include "core/error.h"
#include "io/image_io.h"
#include "plant/mujoco_plant.h"
#include "plant/servo_plant.h"
#include "plant/world_resolve.h"
#include "scenario/scenario.h"
#include "scenario/scenario_poses.h"

namespace pmvs::app {
namespace {

struct RenderArgs {
  std::string input, out, gl, depth;
  bool initial = false;
  std::vector<double> joints, camera_pose;
  std::vector<std::string> sets;
};

bool EndsWith(const std::string& s, const std::string& t) {
  return s.size() >= t.size() && s.compare(s.size() - t.size(), t.size(), t) == 0;
}

int Render(const RenderArgs& a) {
  CheckFinite("--joints", a.joints);
  CheckFinite("--camera-pose", a.camera_pose);
  std::vector<std::string> sets = a.sets;
  if (!a.gl.empty()) sets.push_back("camera.gl=" + a.gl);
  // An MJCF scene is rendered with the default scenario's camera, texture and target.
  if (EndsWith(a.input, ".xml")) sets.push_back("scene=" + a.input);
  const Scenario sc = ResolveWorld(a.input.empty() || EndsWith(a.input, ".xml")
                                       ? LoadDefaultScenario(sets)
                                       : LoadScenario(a.input, sets));
  if (!a.joints.empty() && !a.depth.empty()) {
    throw InputError("--depth: not with --joints (use --camera-pose)");
  }
  if (!a.joints.empty()) {  // joint positions: the MuJoCo world itself
    if (sc.robot.model == kRaycastModel) {
      throw InputError("--joints: robot.model raycast has no joints (use --camera-pose)");
    }
    std::unique_ptr<ServoWorld> w = CreateServoWorld(sc);
    if (w->m()->nq < 6) {
      throw InputError("--joints: robot.model " + sc.robot.model + " has no joints (use --camera-pose)");
    }
    for (int i = 0; i < 6; ++i) w->d()->qpos[i] = a.joints[i];
    mj_forward(w->m(), w->d());
    WritePng(a.out, w->renderer->RenderRgb(w->d(), w->scene.camera_id));
    std::printf("%s\n", a.out.c_str());
    return kExitOk;
  }
  std::unique_ptr<ServoPlant> w = MakeServoPlant(sc);
  if (!a.camera_pose.empty()) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    const double k = M_PI / 180;
    T.linear() = RotationXYZ(a.camera_pose[3] * k, a.camera_pose[4] * k, a.camera_pose[5] * k);
    T.translation() << a.camera_pose[0], a.camera_pose[1], a.camera_pose[2];
    w->PlaceCamera(T);
  } else {
    w->PlaceCamera(w->world_T_target() *
                   (a.initial ? InitialTargetPose(sc) : DesiredTargetPose(sc)).inverse());
  }
  WritePng(a.out, w->RenderRgb());
  std::printf("%s\n", a.out.c_str());
  if (!a.depth.empty()) {
    GrayImage gray;
    DepthImage depth;
    w->RenderGrayDepth(&gray, &depth);
    WriteDepthPng(a.depth, depth);
    std::printf("%s\n", a.depth.c_str());
  }
  return kExitOk;
}

}  // namespace

CommandAction AddRenderCommand(CLI::App& app) {
  auto a = std::make_shared<RenderArgs>();
  CLI::App* c = app.add_subcommand("render", "Render the camera view of a scenario or scene to PNG");
  c->add_option("input", a->input, "scenario YAML or MJCF scene (default: the built-in scenario)");
  c->add_option("--out", a->out, "output PNG")->required();
  c->add_option("--depth", a->depth,
                "also the metric depth of the view: 16-bit PNG in millimetres, 0 where nothing is "
                "seen (not with --joints)");
  c->add_flag("--initial", a->initial, "the initial view (default: the desired view)");
  auto* j = c->add_option("--joints", a->joints, "joint positions q1..q6 (m, rad)")->expected(6);
  c->add_option("--camera-pose", a->camera_pose,
                "world pose of the camera: x y z (m) rx ry rz (deg, R = Rx Ry Rz; CV frame)")
      ->expected(6)
      ->excludes(j);
  c->add_option("--set", a->sets, "override a scenario key: key.path=value (repeatable)");
  c->add_option("--gl", a->gl, "GL backend: osmesa or egl");
  return [a] { return Render(*a); };
}

}  // namespace pmvs::app
