#include "loop/fingerprint.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "control/law_variants.h"
#include "control/servo_law.h"
#include "core/error.h"
#include "loop/servo_run.h"
#include "loop/stop_policy.h"
#include "perturb/perturbation_engine.h"
#include "plant/mujoco_probe.h"
#include "plant/servo_plant.h"
#include "robot/robot_names.h"
#include "robot/target_surface.h"
#include "scenario/scenario.h"
#include "scenario/scenario_poses.h"

namespace pmvs {
namespace {

namespace fs = std::filesystem;

constexpr int kVersion = 1;

// FNV-1a, 64 bits.
struct Hash {
  std::uint64_t h = 1469598103934665603ull;
  void Add(const std::string& s) {
    for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
    h = (h ^ 0xff) * 1099511628211ull;  // a separator, so that "ab","c" differs from "a","bc"
  }
  void Add(double x) {
    char buf[40];
    if (std::isnan(x)) std::snprintf(buf, sizeof buf, "nan");
    else std::snprintf(buf, sizeof buf, "%.9g", x == 0 ? 0.0 : x);  // -0 reads as 0
    Add(std::string(buf));
  }
  std::string Hex() const {
    char buf[24];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
    return buf;
  }
};

// A cell of log.csv: a number at 9 digits, otherwise its text.
void AddCell(Hash* h, const std::string& cell) {
  char* end = nullptr;
  const double x = std::strtod(cell.c_str(), &end);
  if (!cell.empty() && end == cell.c_str() + cell.size()) h->Add(x);
  else h->Add(cell);
}

// A temporary folder under $TMPDIR, removed with this object.
struct ScratchFolder {
  ScratchFolder() {
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/pmvs_fingerprint_XXXXXX";
    if (!mkdtemp(pattern.data())) throw SetupError("cannot make a temporary folder " + pattern);
    path = pattern;
  }
  ~ScratchFolder() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  std::string path;
};

// The far-ish pose every fingerprint run starts from: 6 DOF, |dT| = 63 mm, |dR| = 14 deg. The
// laws run on the reference renderer (camera.raster: reference, core/plane_warp.h), so that a
// law's entry moves with the law alone; the fast renderer has its own entry (robot:raycast).
const std::vector<std::string> kRaycastRun = {
    "robot.model=raycast",       "camera.raster=reference",   "camera.supersample=2",
    "texture=textures/natural.png",
    "camera.width=160",          "camera.height=120",
    "servo.moments.alpha=full_turn",     "servo.luminance.gain=30",
    "servo.max_iterations=150",  "initial.translation_m=[0.03,-0.02,0.05]",
    "initial.rotation_deg=[6,-5,11]", "output.frame_every=0"};

std::string RunHash(const std::vector<std::string>& sets, const std::string& dir) {
  std::vector<std::string> all = kRaycastRun;
  all.insert(all.end(), sets.begin(), sets.end());
  const Scenario s = LoadDefaultScenario(all);
  RunOptions o;
  o.out_dir = dir;
  o.progress = false;
  o.write_frames = false;
  fs::create_directories(dir);
  const RunResult r = RunServo(s, o);
  Hash h;
  std::ifstream in(dir + "/log.csv");
  for (std::string line; std::getline(in, line);) {
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) AddCell(&h, cell);
    h.Add(std::string("\n"));
  }
  for (const char* k : {"status", "stop_rule", "message"}) h.Add(r.summary[k].get<std::string>());
  h.Add(r.summary["failure"]["cause_inferred"].get<std::string>());
  h.Add(r.summary["success"].get<bool>() ? "1" : "0");
  h.Add(r.summary["law_details"].dump());
  return h.Hex();
}

// The ray-cast plant with its own renderer (core/plane_raster.h), without a law: what it renders
// and where it moves under a fixed twist sequence.
std::string RaycastHash() {
  const Scenario s = LoadDefaultScenario(
      {"robot.model=raycast", "texture=textures/natural.png", "camera.width=160",
       "camera.height=120", "initial.translation_m=[0.03,-0.02,0.05]",
       "initial.rotation_deg=[6,-5,11]"});
  std::unique_ptr<ServoPlant> plant = MakeServoPlant(s);
  plant->PlaceCamera(plant->world_T_target() * InitialTargetPose(s).inverse());
  Hash h;
  for (int i = 0; i < 12; ++i) {
    Vector6d v;
    const double t = 0.5 * i;
    v << 0.2 * std::sin(t), -0.15 * std::cos(0.7 * t), 0.4 * std::sin(0.3 * t), 0.5 * std::sin(t),
        -0.4, 0.9 * std::cos(t);
    plant->Move(v, 1.0 / s.camera.rate_hz);
    const GrayImage image = plant->RenderGray();
    for (Eigen::Index k = 0; k < image.size(); ++k) h.Add(static_cast<double>(image.data()[k]));
    const Eigen::Isometry3d T = plant->CameraPose();
    for (int k = 0; k < 3; ++k) h.Add(T.translation()(k));
  }
  return h.Hex();
}

// A MuJoCo robot model moved by a fixed sequence of twists, without a renderer
// (plant/mujoco_probe.h).
std::string RobotHash(const std::string& model, std::vector<std::string> sets = {}) {
  sets.insert(sets.begin(), "robot.model=" + model);
  const Scenario s = LoadDefaultScenario(sets);
  std::unique_ptr<PlantCarrier> robot = MakeMujocoCarrier(s);
  robot->PlaceCamera(BodyToCvTarget(TargetWorldPose(s)) * InitialTargetPose(s).inverse());
  Hash h;
  for (int i = 0; i < 60; ++i) {
    Vector6d v;
    const double t = 0.1 * i;
    v << 0.05 * std::sin(t), -0.04 * std::cos(0.7 * t), 0.03, 0.2 * std::sin(0.5 * t),
        -0.1, 0.3 * std::cos(t);
    const FrameMotion f = robot->Move(v, 1.0 / s.camera.rate_hz);
    const Eigen::Isometry3d T = robot->CameraPose();
    for (int k = 0; k < 3; ++k) h.Add(T.translation()(k));
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) h.Add(T.linear()(r, c));
    for (int k = 0; k < 6; ++k) h.Add(robot->JointPositions()(k));
    h.Add(f.tracking_error);
    h.Add(f.joint_limit ? 1.0 : 0.0);
  }
  return h.Hex();
}

// The world-side perturbations on the MuJoCo model (robot.model gantry), without a renderer: what
// they write into the model and data (lights, material, occluder bodies, the texture) at teach
// time and over 3 s (plant/mujoco_probe.h).
std::string WorldPerturbationHash() {
  const Scenario s = LoadDefaultScenario(
      {"perturbations.teach_lighting=[{light: key, diffuse: 0.75}, {light: fill, diffuse: 1.3}]",
       "perturbations.lighting=[{light: key, start_s: 0.5, end_s: 1.5, diffuse: 0.6}, "
       "{light: fill, kind: sine, diffuse: 1, amplitude: 0.2, frequency_hz: 0.5}, "
       "{light: key, start_s: 2, direction: [-0.6, -0.4, -2]}]",
       "perturbations.material={specular: 0.5, shininess: 0.3}",
       "perturbations.occluders=[{shape: box, size: [0.03, 0.02, 0.01], path: [{t_s: 0, "
       "position_m: [-0.3, 0, 0.4]}, {t_s: 2, position_m: [0.3, 0.05, 0.4]}]}]",
       "perturbations.static_occlusion=[{rect_uv: [0.1, 0.1, 0.3, 0.4], gray: 40}]"});
  std::vector<double> times;
  for (int i = 0; i <= 30; ++i) times.push_back(0.1 * i);
  Hash h;
  for (const WorldPerturbationState& state : TraceWorldPerturbations(s, times)) {
    for (double x : state.values) h.Add(x);
    h.Add(std::to_string(state.texture));
  }
  return h.Hex();
}

// The shipped world (docs/3d_scenes.md, "Any MJCF world") as the MuJoCo plant composes and
// resolves it, without a renderer (plant/mujoco_probe.h, ProbeWorld).
std::string WorldsHash() {
  Hash h;
  for (const char* model : {"free_camera", "gantry"}) {
    const Scenario s = LoadDefaultScenario(
        {"scene=models/worlds/torus.xml", std::string("robot.model=") + model,
         "initial.translation_m=[0.03, -0.02, 0.05]", "initial.rotation_deg=[5, -4, 10]"});
    for (double x : ProbeWorld(s)) h.Add(x);
  }
  return h.Hex();
}

// perturbations.depth_sensor on a fixed depth map: a plane turned 40 degrees with a box 5 cm
// proud of it, over three frames (noise, quantisation, edges, grazing incidence,
// misregistration, latency), then the desired view's map at teach, through the perturbation
// engine, as a servo run applies them.
std::string DepthSensorHash() {
  const Scenario s = LoadDefaultScenario(
      {"camera.width=96", "camera.height=72",
       "perturbations.depth_sensor={noise_z2: 0.004, quantize_mm: 2, min_range_m: 0.3, "
       "max_range_m: 1.6, edge_jump_m: 0.01, grazing_deg: 70, shift_px: [1.5, -1], "
       "rotation_deg: 2, latency_frames: 1, seed: 7}"});
  const std::unique_ptr<PerturbationEngine> e =
      MakePerturbationEngine(s.perturbations, PerturbationContextOf(s), nullptr);
  const Intrinsics k = PinholeFromFovy(96, 72, s.camera.fovy_deg);
  auto map = [&](int it) {
    DepthImage d(72, 96);
    for (int v = 0; v < 72; ++v)
      for (int u = 0; u < 96; ++u) {
        const double x = k.x(u);
        const double z = 1 / ((std::sin(0.7) * x + std::cos(0.7)) / (0.8 + 0.01 * it));
        d(v, u) = static_cast<float>(u > 30 && u < 60 && v > 20 && v < 50 ? z - 0.05 : z);
      }
    return d;
  };
  Hash h;
  for (int it = 0; it < 3; ++it) {
    DepthImage d = map(it);
    e->ProcessDepth(&d, it);
    for (Eigen::Index i = 0; i < d.size(); ++i) h.Add(d.data()[i]);
  }
  // The desired view's depth at teach, as a law with servo.depth: desired or mean is taught it.
  DepthImage taught = map(0);
  e->ProcessTaughtDepth(&taught);
  for (Eigen::Index i = 0; i < taught.size(); ++i) h.Add(taught.data()[i]);
  return h.Hex();
}

// Every target shape at its default keys (docs/3d_scenes.md), without MuJoCo: the mesh the scene
// loader puts in place of the plane's slab (vertices, normals, texture coordinates, faces and the
// floor's depth), and the surface point and offset that the plane_crossed rule and the checks read,
// on a grid over the 0.4 m target.
std::string ShapesHash() {
  const double w = 0.4, h = 0.4;
  Hash hash;
  for (const auto& [name, kind] : TargetShapeNames()) {
    TargetShape s;
    s.kind = kind;
    hash.Add(name);
    const TargetMeshText m = TargetMesh(s, w, h);
    for (const std::string* t : {&m.vertex, &m.normal, &m.texcoord, &m.face}) hash.Add(*t);
    hash.Add(m.min_z);
    for (int j = 0; j <= 8; ++j)
      for (int i = 0; i <= 8; ++i) {
        const double x = w * (i / 8.0 - 0.5), y = h * (j / 8.0 - 0.5);
        const Eigen::Vector3d p = SurfacePoint(s, w, h, x, y);
        for (int k = 0; k < 3; ++k) hash.Add(p(k));
        hash.Add(SurfaceOffset(s, w, h, p + Eigen::Vector3d(0.01, -0.02, 0.05)));
      }
  }
  return hash.Hex();
}

// The stop windows every law variant gets (each law's own time constant, docs/stop_rules.md),
// under the default gains and under others: another law's gain, the adaptive gain, dom's 2 Hz
// presets. A law's run at the defaults cannot see a change that only other gains expose.
std::string StopWindowsHash() {
  const std::vector<std::vector<std::string>> settings = {
      {},
      {"servo.moments.gain=0.4", "servo.weighted.gain=0.8", "servo.luminance.gain=20",
       "servo.pgm.gain=25", "servo.dom.gain=0.3", "camera.rate_hz=25"},
      {"servo.adaptive_gain.enabled=true"},
      {"servo.dom.preset=2023_05", "camera.rate_hz=2"},
  };
  Hash h;
  for (const LawVariant& v : LawVariants()) {
    for (const std::vector<std::string>& more : settings) {
      std::vector<std::string> sets = v.sets;
      sets.insert(sets.end(), more.begin(), more.end());
      const Scenario s = LoadDefaultScenario(sets);
      const std::unique_ptr<ServoLaw> law = MakeServoLaw(s.servo);
      h.Add(v.name);
      h.Add(ToJson(MakeStopWindows(s.servo.stop, LawGain(*law, s.servo), 1.0 / s.camera.rate_hz))
                .dump());
    }
  }
  return h.Hex();
}

}  // namespace

nlohmann::json BehaviourFingerprint() {
  ScratchFolder tmp;
  nlohmann::json entries = nlohmann::json::object();
  for (const ServoLawInfo& law : ServoLawRegistry()) {
    entries["law:" + law.name] = RunHash({"servo.law=" + law.name}, tmp.path + "/" + law.name);
  }
  entries["sensor"] = RunHash(
      {"perturbations.sensor={noise_sigma: 3, blur_sigma_px: 0.8, vignetting: 0.2, quantize: "
       "true, latency_frames: 1, seed: 5}",
       "perturbations.exposure={gain: 1.1, offset: 2}",
       "perturbations.calibration={fx_scale: 1.02, cx_offset_px: 1.5, zstar_scale: 1.05, "
       "hand_eye_rotation_deg: [0.5, 0, 0.5]}",
       "perturbations.robot={control_rate_hz: 15}", "servo.moments.black_level=6"},
      tmp.path + "/sensor");
  for (const std::string& model : RobotModelNames()) {
    if (model != kRaycastModel) entries["robot:" + model] = RobotHash(model);
  }
  entries["robot:raycast"] = RaycastHash();
  // The gantry with other servo gains on a finer step (robot.servo_stiffness), which the default
  // entry does not reach.
  entries["robot:gantry_servos"] =
      RobotHash("gantry", {"robot.servo_stiffness=10", "physics.timestep=0.0002"});
  entries["world"] = WorldPerturbationHash();
  entries["scene:worlds"] = WorldsHash();
  entries["depth_sensor"] = DepthSensorHash();
  entries["scene:shapes"] = ShapesHash();
  entries["stop_windows"] = StopWindowsHash();
  return {{"version", kVersion}, {"entries", entries}};
}

}  // namespace pmvs
