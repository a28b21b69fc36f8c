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
#include "perturb/perturbation.h"
#include "perturb/perturbations.h"
#include "robot/robot_config.h"
#include "robot/target_surface.h"
#include "scenario/success_config.h"

namespace pmvs {

class FieldVisitor;  // schema/fields.h

struct CameraConfig {
  int width = 640;
  int height = 480;
  double fovy_deg = 45.0;  // MuJoCo's vertical field of view
  double rate_hz = 30.0;   // frames (and control updates) per simulated second
  int msaa = 0;            // multisample count, 0 = off
  std::string gl;          // "osmesa", "egl", or "" = pick one that works
  // The ray-cast plant's renderer (robot.model raycast, plant/raycast_plant.h): kSimd is
  // core/plane_raster.h (single precision, SIMD, mipmaps), kReference core/plane_warp.h's WarpPlane
  // (double precision, the math tests' image truth, no mipmaps; the law fingerprints run on it).
  enum class Raster { kSimd, kReference };
  Raster raster = Raster::kSimd;
  // The ray-cast renderer's sub-samples per pixel side: 1 samples the texture once per pixel at its
  // level of detail, as MuJoCo does without MSAA; n averages n x n sub-samples.
  int supersample = 1;
  int threads = 1;  // the ray-cast renderer's threads (one per campaign worker by default)
};

struct TargetConfig {
  double size_m = 0.4;  // width of the texture in metres; the height follows its aspect ratio
  TargetShape shape;    // the plane, or a surface with relief (robot/target_surface.h)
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

struct OutputConfig {
  std::string dir;       // default "runs/<name>", relative to the working directory
  int frame_every = 10;  // save every n-th frame; 0 = only initial, desired and final
  bool save_diff = true;
  // frames/depth_%05d.png beside each saved frame, and desired_depth.png: the metric depth as
  // 16-bit PNG in millimetres (io/image_io.h, WriteDepthPng).
  bool depth_frames = false;
  bool report = false;
  bool overwrite = false;  // replace the outputs of an earlier run in dir (else refused)
};

struct Scenario {
  std::string name;  // default: the file's stem ("default" for the built-in scenario)
  std::string description;
  std::string scene = "models/scene_plane.xml";   // absolute after parsing (known to exist)
  std::string texture = "textures/graffiti.png";  // absolute after parsing (known to exist)
  CameraConfig camera;
  TargetConfig target;
  DesiredConfig desired;
  InitialConfig initial;
  ServoConfig servo;
  SuccessConfig success;
  PhysicsConfig physics;
  RobotConfig robot;
  Perturbations perturbations;
  OutputConfig output;

  // Where it came from; not part of the schema, so ToJson leaves these out.
  std::string source;             // the file, or "<default>"
  std::vector<std::string> sets;  // the --set overrides applied, in order
};

// The schema: every key of each struct, once (scenario_fields.cc; the servo block's in
// control/servo_config.cc, the perturbations' in src/perturb, one file each).
void Fields(FieldVisitor& v, CameraConfig& c);
void Fields(FieldVisitor& v, TargetConfig& t);
void Fields(FieldVisitor& v, DesiredConfig& d);
void Fields(FieldVisitor& v, InitialConfig& i);
void Fields(FieldVisitor& v, OutputConfig& o);
void Fields(FieldVisitor& v, Scenario& s);

// What the perturbation mechanisms need of the rest of the scenario (perturb/perturbation.h).
inline PerturbationContext PerturbationContextOf(const Scenario& s) {
  return {s.camera.rate_hz, s.robot.model,
          PinholeFromFovy(s.camera.width, s.camera.height, s.camera.fovy_deg)};
}

// Parses a scenario file; `sets` are "key.path=value" overrides applied before validation. A
// relative path that is not in the working folder is looked up in the share folder
// (io/share_dir.h), as the scenario's own files are. Throws InputError with a one-line message naming the file and the key path.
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
