// Strict parsing of a scenario's YAML text into a Scenario: every key is known, typed and
// range-checked, and referenced files exist, before a run starts (scenarios/README.md).
#include <climits>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "scenario/scenario.h"
#include "scenario/scenario_internal.h"
#include "scenario/scenario_yaml.h"

namespace pmvs {
namespace {

namespace fs = std::filesystem;
using scenario_yaml::Context;
using scenario_yaml::Fail;
using scenario_yaml::MapReader;
using scenario_yaml::NonNegative;
using scenario_yaml::Positive;
using scenario_yaml::Range;

const std::vector<std::string> kFeatures = {"xn", "yn", "an", "sx", "sy", "alpha", "px", "py"};
const std::vector<std::string> kDof = {"vx", "vy", "vz", "wx", "wy", "wz"};

bool IsValidName(const std::string& name) {
  if (name.empty() || name == "." || name == "..") return false;
  for (unsigned char c : name) {
    if (!std::isalnum(c) && c != '_' && c != '-' && c != '.') return false;
  }
  return true;
}

// Relative paths are looked up under the repository root first, then next to the scenario, so
// that shipped scenarios name "models/..." and a user's scenario can sit beside its own files.
std::string ResolveFile(MapReader& r, const std::string& key, const std::string& fallback,
                        const fs::path& scenario_dir) {
  std::string rel = fallback;
  r.String(key, &rel);
  const YAML::Node node = r.Get(key);
  if (rel.empty()) Fail(r.ctx(), r.PathOf(key), node, "must name a file, got an empty string");
  std::vector<fs::path> candidates;
  if (fs::path(rel).is_absolute()) {
    candidates.push_back(rel);
  } else {
    candidates.push_back(fs::path(PMVS_SOURCE_DIR) / rel);
    candidates.push_back(fs::absolute(scenario_dir / rel).lexically_normal());
  }
  std::error_code ec;
  for (const auto& c : candidates) {
    if (fs::is_regular_file(c, ec)) return fs::absolute(c).lexically_normal().string();
  }
  std::string looked = candidates[0].string();
  if (candidates.size() > 1) looked += " or " + candidates[1].string();
  Fail(r.ctx(), r.PathOf(key), node, "file not found: " + rel + " (looked for " + looked + ")");
}

void ParseCamera(MapReader r, CameraConfig* c) {
  r.Int("width", &c->width, 1, 16384);
  r.Int("height", &c->height, 1, 16384);
  r.Double("fovy_deg", &c->fovy_deg, Range{0, 180, true, true, "must be a number in (0, 180)"});
  r.Double("rate_hz", &c->rate_hz, Positive());
  r.Int("msaa", &c->msaa, 0, 16);
  r.OneOf("gl", &c->gl, {"", "osmesa", "egl"});
  r.Finish();
}

void ParseTarget(MapReader r, TargetConfig* t) {
  r.Double("size_m", &t->size_m, Positive());
  MapReader pose(r.ctx(), r.Get("pose"), r.PathOf("pose"));
  pose.Vec3("position_m", &t->position_m, scenario_yaml::AnyFinite());
  pose.Vec3("rotation_deg", &t->rotation_deg, scenario_yaml::AnyFinite());
  pose.Finish();
  r.Finish();
}

void ParseServo(MapReader r, ServoConfig* s) {
  const Context& ctx = r.ctx();
  r.String("law", &s->law);
  if (!IsValidName(s->law)) Fail(ctx, r.PathOf("law"), r.Get("law"), "must be a law's name");
  r.NameList("features", &s->features, kFeatures);
  r.NameList("dof", &s->dof, kDof);
  r.Double("gain", &s->gain, Positive());
  {
    MapReader a(ctx, r.Get("adaptive_gain"), r.PathOf("adaptive_gain"));
    AdaptiveGainConfig& g = s->adaptive_gain;
    a.Bool("enabled", &g.enabled);
    a.Double("at_zero", &g.at_zero, Positive());
    a.Double("at_infinity", &g.at_infinity, Positive());
    a.Double("slope_at_zero", &g.slope_at_zero, Positive());
    if (g.at_zero < g.at_infinity) {
      Fail(ctx, a.PathOf("at_zero"), a.Get("at_zero"),
           "must be at least at_infinity (" + std::to_string(g.at_infinity) + ")");
    }
    a.Finish();
  }
  r.OneOf("interaction", &s->interaction, {"desired", "current", "mean"});
  r.Int("max_iterations", &s->max_iterations, 1, INT_MAX);
  r.Double("tolerance", &s->tolerance, Positive());
  r.Double("still_velocity", &s->still_velocity, Positive());
  {
    MapReader l(ctx, r.Get("luminance"), r.PathOf("luminance"));
    LuminanceConfig& c = s->luminance;
    l.Int("border_px", &c.border_px, 0, INT_MAX);
    l.Double("mu_initial", &c.mu_initial, NonNegative());
    l.Double("mu_final", &c.mu_final, NonNegative());
    l.Int("switch_iteration", &c.switch_iteration, 0, INT_MAX);
    l.Double("tolerance", &c.tolerance, Positive());
    l.Double("gain", &c.gain, Positive());
    l.OneOf("method", &c.method, {"levenberg_marquardt", "gauss_newton"});
    l.Finish();
  }
  {
    MapReader h(ctx, r.Get("hybrid"), r.PathOf("hybrid"));
    h.Double("switch_feature_error", &s->hybrid.switch_feature_error, NonNegative());
    h.Double("switch_image_error", &s->hybrid.switch_image_error, NonNegative());
    h.Finish();
  }
  {
    MapReader b(ctx, r.Get("border"), r.PathOf("border"));
    b.OneOf("policy", &s->border.policy, {"warn", "stop"});
    b.Int("margin_px", &s->border.margin_px, 0, INT_MAX);
    b.Finish();
  }
  r.Double("lost_m00_fraction", &s->lost_m00_fraction,
           Range{0, 1, true, true, "must be a number in (0, 1)"});
  r.Int("divergence_frames", &s->divergence_frames, 1, INT_MAX);
  {
    MapReader w(ctx, r.Get("weighted"), r.PathOf("weighted"));
    w.Double("K", &s->weighted.K, NonNegative());
    w.Finish();
  }
  r.Bool("intensity_compensation", &s->intensity_compensation);
  r.Double("black_level", &s->black_level,
           Range{0, 255, false, true, "must be a number of gray levels in [0, 255)"});
  r.Finish();
}

void ParseRobot(MapReader r, RobotConfig* c) {
  YAML::Node n = r.Get("joint_velocity_limit");
  if (n.IsDefined()) {
    c->joint_velocity_limit = scenario_yaml::ReadVector(
        r.ctx(), n, r.PathOf("joint_velocity_limit"), 6, Positive(), /*scalar_ok=*/true);
  }
  r.Double("damping", &c->damping, NonNegative());
  r.Finish();
}

void ParseOutput(MapReader r, OutputConfig* o) {
  r.String("dir", &o->dir);
  if (r.Has("dir") && o->dir.empty()) {
    Fail(r.ctx(), r.PathOf("dir"), r.Get("dir"), "must name a folder, got an empty string");
  }
  r.Int("frame_every", &o->frame_every, 0, INT_MAX);
  r.Bool("save_diff", &o->save_diff);
  r.Bool("report", &o->report);
  r.Finish();
}

Scenario ParseTree(YAML::Node root, const std::string& source, const fs::path& scenario_dir,
                   const std::vector<std::string>& sets) {
  Context ctx{source, {}};
  if (root.IsNull()) root.reset(YAML::Node(YAML::NodeType::Map));
  if (!root.IsMap())
    Fail(ctx, "", root, "a scenario must be a YAML map, got " + scenario_yaml::Describe(root));
  scenario_internal::ApplyOverrides(root, sets, &ctx);

  Scenario s;
  s.source = source;
  s.sets = sets;
  MapReader r(ctx, root, "");
  const std::string stem = fs::path(source).stem().string();
  s.name = IsValidName(stem) ? stem : "scenario";
  r.String("name", &s.name);
  if (!IsValidName(s.name)) {
    Fail(ctx, "name", r.Get("name"),
         "must be a non-empty name of letters, digits, '_', '-' and '.', got " + s.name);
  }
  r.String("description", &s.description);
  s.scene = ResolveFile(r, "scene", "models/scene_plane.xml", scenario_dir);
  s.texture = ResolveFile(r, "texture", "textures/graffiti.png", scenario_dir);
  ParseCamera(MapReader(ctx, r.Get("camera"), "camera"), &s.camera);
  ParseTarget(MapReader(ctx, r.Get("target"), "target"), &s.target);
  {
    MapReader d(ctx, r.Get("desired"), "desired");
    d.Double("depth_m", &s.desired.depth_m, Positive());
    d.Double("rotation_deg", &s.desired.rotation_deg, scenario_yaml::AnyFinite());
    d.Finish();
  }
  {
    MapReader i(ctx, r.Get("initial"), "initial");
    i.Vec3("translation_m", &s.initial.translation_m, scenario_yaml::AnyFinite());
    i.Vec3("rotation_deg", &s.initial.rotation_deg, scenario_yaml::AnyFinite());
    i.Finish();
  }
  ParseServo(MapReader(ctx, r.Get("servo"), "servo"), &s.servo);
  {
    MapReader p(ctx, r.Get("physics"), "physics");
    p.Double("timestep", &s.physics.timestep, Positive());
    p.Bool("gravity_compensation", &s.physics.gravity_compensation);
    // One camera frame must span at least one physics step.
    if (s.physics.timestep > 1.0 / s.camera.rate_hz) {
      Fail(ctx, "physics.timestep", p.Get("timestep"),
           "must not exceed one camera frame (1 / camera.rate_hz = " +
               std::to_string(1.0 / s.camera.rate_hz) + " s)");
    }
    p.Finish();
  }
  ParseRobot(MapReader(ctx, r.Get("robot"), "robot"), &s.robot);
  s.perturbations =
      scenario_internal::ParsePerturbations(ctx, r.Get("perturbations"), "perturbations");
  ParseOutput(MapReader(ctx, r.Get("output"), "output"), &s.output);
  if (s.output.dir.empty()) s.output.dir = "runs/" + s.name;
  r.Finish();
  return s;
}

}  // namespace

Scenario ParseScenario(const std::string& yaml_text, const std::string& source_name,
                       const std::vector<std::string>& sets) {
  return scenario_yaml::ParseYamlDocument(
      yaml_text, source_name,
      [&](YAML::Node root, const fs::path& dir) { return ParseTree(root, source_name, dir, sets); });
}

Scenario LoadScenario(const std::string& path, const std::vector<std::string>& sets) {
  return ParseScenario(scenario_yaml::ReadYamlFile(path, "scenario"), path, sets);
}

}  // namespace pmvs
