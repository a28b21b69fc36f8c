// A scenario: everything one servo run needs, as plain structs with the defaults of the paper's
// 6-DOF simulation. Each struct has one Fields() (scenario_fields*.cc, docs/schema.md) naming its
// keys, which the strict parser, ToJson and the documentation test all walk; scenarios/README.md
// documents every key. A typo in a key is an error rather than a silently ignored setting.
#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "control/servo_config.h"
#include "core/pose.h"

namespace pmvs {

class FieldVisitor;  // schema/fields.h

struct CameraConfig {
  int width = 640;
  int height = 480;
  double fovy_deg = 45.0;  // MuJoCo's vertical field of view
  double rate_hz = 30.0;   // frames (and control updates) per simulated second
  int msaa = 0;            // multisample count, 0 = off
  std::string gl;          // "osmesa", "egl", or "" = pick one that works
};

struct TargetConfig {
  double size_m = 0.4;  // width of the texture in metres; the height follows its aspect ratio
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();    // world pose of the target frame
  Eigen::Vector3d rotation_deg = Eigen::Vector3d::Zero();  // R = Rx Ry Rz (ViSP vpRxyzVector)
};

struct DesiredConfig {
  double depth_m = 0.8;        // Z*
  double rotation_deg = 10.0;  // target rotation about the optical axis: R* = Rz(rotation_deg)
};

struct InitialConfig {
  Eigen::Vector3d translation_m = Eigen::Vector3d::Zero();  // dT
  Eigen::Vector3d rotation_deg = Eigen::Vector3d::Zero();   // dR, R(dR) = Rx Ry Rz
};

struct PhysicsConfig {
  double timestep = 0.002;
  bool gravity_compensation = true;
};

struct RobotConfig {
  Vector6d joint_velocity_limit = (Vector6d() << 0.5, 0.5, 0.5, 1, 1, 1).finished();
  double damping = 1e-3;  // damped least squares on the Jacobian
};

// ---- Perturbations (their mechanisms live in src/perturb; docs/robustness.md) ----

// A light change. Gains multiply the light's colour in the model; a scalar gain applies to R, G
// and B alike. step: the values hold from start_s to end_s (or forever); ramp: they go linearly
// from the model's values at start_s to these at end_s; sine: gain(t) = g (1 + amplitude
// sin(2 pi frequency_hz (t - start_s))) between start_s and end_s.
struct LightingEvent {
  std::string light = "all";  // a light's name in the model, "all", "headlight" or "ambient"
  double start_s = 0.0;
  std::optional<double> end_s;
  std::string kind = "step";  // "step", "ramp" or "sine"
  std::optional<Eigen::Vector3d> diffuse;
  std::optional<Eigen::Vector3d> ambient;
  std::optional<Eigen::Vector3d> specular;
  std::optional<Eigen::Vector3d> position;   // world frame, metres
  std::optional<Eigen::Vector3d> direction;  // world frame; the lighting normalises it
  double frequency_hz = 0.0;
  double amplitude = 0.0;
};

// Target material, MuJoCo's units (each in [0, 1]); unset = the model's value.
struct MaterialPerturbation {
  std::optional<double> specular;
  std::optional<double> shininess;
  std::optional<double> reflectance;
};

struct OccluderWaypoint {
  double t_s = 0.0;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  // world frame
};

// A moving body between camera and target; its position is interpolated linearly along the path
// and held at the ends.
struct Occluder {
  std::string shape = "box";  // "box", "sphere" or "cylinder" (MuJoCo geom size semantics)
  Eigen::Vector3d size = Eigen::Vector3d::Constant(0.05);
  Eigen::Vector4d rgba = Eigen::Vector4d(0.5, 0.5, 0.5, 1.0);
  std::vector<OccluderWaypoint> path;  // t_s strictly increasing, at least one
};

// A rectangle of the texture painted over for the whole run (but not in the desired image).
struct StaticOcclusion {
  Eigen::Vector4d rect_uv = Eigen::Vector4d(0.0, 0.0, 0.0, 0.0);  // u0 v0 u1 v1, texture fraction
  double gray = 0.0;                                              // 0..255
};

struct SensorPerturbation {
  double noise_sigma = 0.0;    // additive Gaussian noise, gray levels (0..255 scale)
  bool quantize = false;       // round to 8 bits after noise
  double blur_sigma_px = 0.0;  // Gaussian blur
  double vignetting = 0.0;     // fractional darkening at the image corners, 0..1
  int latency_frames = 0;      // the law sees the image this many frames late
  std::uint64_t seed = 1;
};

// Errors in what the controller believes, not in the simulated world.
struct CalibrationPerturbation {
  double fx_scale = 1.0;
  double fy_scale = 1.0;
  double cx_offset_px = 0.0;
  double cy_offset_px = 0.0;
  double zstar_scale = 1.0;
  Eigen::Vector3d hand_eye_rotation_deg = Eigen::Vector3d::Zero();
};

struct RobotPerturbation {
  std::optional<double> joint_velocity_saturation;  // rad/s (or m/s) cap on every joint
  std::optional<double> control_rate_hz;            // commands updated at this rate instead
};

struct Perturbations {
  std::vector<LightingEvent> lighting;
  std::vector<LightingEvent> teach_lighting;  // times unused: applies to the desired image
  std::optional<MaterialPerturbation> material;
  std::vector<Occluder> occluders;
  std::vector<StaticOcclusion> static_occlusion;  // a map or a list of maps in YAML
  SensorPerturbation sensor;
  CalibrationPerturbation calibration;
  RobotPerturbation robot;
};

struct OutputConfig {
  std::string dir;       // default "runs/<name>", relative to the working directory
  int frame_every = 10;  // save every n-th frame; 0 = only initial, desired and final
  bool save_diff = true;
  bool report = false;
};

struct Scenario {
  std::string name;  // default: the file's stem ("default" for the built-in scenario)
  std::string description;
  std::string scene = "models/scene_plane.xml";  // absolute after parsing (known to exist)
  std::string texture = "textures/graffiti.png";  // absolute after parsing (known to exist)
  CameraConfig camera;
  TargetConfig target;
  DesiredConfig desired;
  InitialConfig initial;
  ServoConfig servo;
  PhysicsConfig physics;
  RobotConfig robot;
  Perturbations perturbations;
  OutputConfig output;

  // Where it came from; not part of the schema, so ToJson leaves these out.
  std::string source;             // the file, or "<default>"
  std::vector<std::string> sets;  // the --set overrides applied, in order
};

// The schema: every key of each struct, once (scenario_fields.cc, scenario_fields_perturbations.cc).
void Fields(FieldVisitor& v, CameraConfig& c);
void Fields(FieldVisitor& v, TargetConfig& t);
void Fields(FieldVisitor& v, DesiredConfig& d);
void Fields(FieldVisitor& v, InitialConfig& i);
void Fields(FieldVisitor& v, PhysicsConfig& p);
void Fields(FieldVisitor& v, RobotConfig& r);
void Fields(FieldVisitor& v, MaterialPerturbation& m);
void Fields(FieldVisitor& v, Occluder& o);
void Fields(FieldVisitor& v, StaticOcclusion& s);
void Fields(FieldVisitor& v, SensorPerturbation& s);
void Fields(FieldVisitor& v, CalibrationPerturbation& c);
void Fields(FieldVisitor& v, RobotPerturbation& r);
void Fields(FieldVisitor& v, Perturbations& p);
void Fields(FieldVisitor& v, OutputConfig& o);
void Fields(FieldVisitor& v, Scenario& s);

// Parses a scenario file; `sets` are "key.path=value" overrides applied before validation.
// Throws InputError with a one-line message naming the file and the key path.
Scenario LoadScenario(const std::string& path, const std::vector<std::string>& sets = {});
// The built-in scenario (identical to scenarios/paper_sim_6dof.yaml).
Scenario LoadDefaultScenario(const std::vector<std::string>& sets = {});
// Parses YAML text; source_name names it in errors, and its folder is where relative paths are
// looked up after the repository root.
Scenario ParseScenario(const std::string& yaml_text, const std::string& source_name,
                       const std::vector<std::string>& sets = {});
// The built-in scenario's YAML text.
const std::string& DefaultScenarioText();

// The resolved scenario as JSON with the schema's keys (for summary.json), and as YAML text that
// parses back to the same scenario.
nlohmann::json ToJson(const Scenario& scenario);
std::string ToYaml(const Scenario& scenario);

}  // namespace pmvs
