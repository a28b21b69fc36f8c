// The scenario's schema: every key of scenario.h once, with its type, range and checks
// (schema/fields.h). The parser, ToJson and the documentation test all walk it; scenarios/README.md
// says what each key means.
#include <cctype>
#include <climits>
#include <string>

#include "scenario/scenario.h"
#include "scenario/scenario_internal.h"
#include "schema/fields.h"

namespace pmvs {
namespace {

const std::vector<std::string> kFeatures = {"xn", "yn", "an", "sx", "sy", "alpha", "px", "py"};
const std::vector<std::string> kDof = {"vx", "vy", "vz", "wx", "wy", "wz"};

}  // namespace

bool scenario_internal::IsValidName(const std::string& name) {
  if (name.empty() || name == "." || name == "..") return false;
  for (unsigned char c : name) {
    if (!std::isalnum(c) && c != '_' && c != '-' && c != '.') return false;
  }
  return true;
}

void Fields(FieldVisitor& v, CameraConfig& c) {
  v.Int("width", c.width, 1, 16384);
  v.Int("height", c.height, 1, 16384);
  v.Double("fovy_deg", c.fovy_deg, Range{0, 180, true, true, "must be a number in (0, 180)"});
  v.Double("rate_hz", c.rate_hz, Positive());
  v.Int("msaa", c.msaa, 0, 16);
  v.OneOf("gl", c.gl, {"", "osmesa", "egl"});
}

void Fields(FieldVisitor& v, TargetConfig& t) {
  v.Double("size_m", t.size_m, Positive());
  v.Map("pose", [&](FieldVisitor& pose) {
    pose.Vector("position_m", t.position_m, AnyFinite());
    pose.Vector("rotation_deg", t.rotation_deg, AnyFinite());
  });
}

void Fields(FieldVisitor& v, DesiredConfig& d) {
  v.Double("depth_m", d.depth_m, Positive());
  v.Double("rotation_deg", d.rotation_deg, AnyFinite());
}

void Fields(FieldVisitor& v, InitialConfig& i) {
  v.Vector("translation_m", i.translation_m, AnyFinite());
  v.Vector("rotation_deg", i.rotation_deg, AnyFinite());
}

void Fields(FieldVisitor& v, AdaptiveGainConfig& g) {
  v.Bool("enabled", g.enabled);
  v.Double("at_zero", g.at_zero, Positive());
  v.Double("at_infinity", g.at_infinity, Positive());
  v.Double("slope_at_zero", g.slope_at_zero, Positive());
  v.Check(g.at_zero >= g.at_infinity, "at_zero",
          "must be at least at_infinity (" + std::to_string(g.at_infinity) + ")");
}

void Fields(FieldVisitor& v, LuminanceConfig& c) {
  v.Int("border_px", c.border_px, 0, INT_MAX);
  v.Double("mu_initial", c.mu_initial, NonNegative());
  v.Double("mu_final", c.mu_final, NonNegative());
  v.Int("switch_iteration", c.switch_iteration, 0, INT_MAX);
  v.Double("tolerance", c.tolerance, Positive());
  v.Double("gain", c.gain, Positive());
  v.OneOf("method", c.method, {"levenberg_marquardt", "gauss_newton"});
}

void Fields(FieldVisitor& v, HybridConfig& h) {
  v.Double("switch_feature_error", h.switch_feature_error, NonNegative());
  v.Double("switch_image_error", h.switch_image_error, NonNegative());
}

void Fields(FieldVisitor& v, BorderConfig& b) {
  v.OneOf("policy", b.policy, {"warn", "stop"});
  v.Int("margin_px", b.margin_px, 0, INT_MAX);
}

void Fields(FieldVisitor& v, WeightedConfig& w) { v.Double("K", w.K, NonNegative()); }

void Fields(FieldVisitor& v, ServoConfig& s) {
  v.String("law", s.law, [](const std::string& law) {
    return scenario_internal::IsValidName(law) ? "" : "must be a law's name";
  });
  v.NameList("features", s.features, kFeatures);
  v.NameList("dof", s.dof, kDof);
  v.Double("gain", s.gain, Positive());
  v.Struct("adaptive_gain", s.adaptive_gain);
  v.OneOf("interaction", s.interaction, {"desired", "current", "mean"});
  v.Int("max_iterations", s.max_iterations, 1, INT_MAX);
  v.Double("tolerance", s.tolerance, Positive());
  v.Double("still_velocity", s.still_velocity, Positive());
  v.Struct("luminance", s.luminance);
  v.Struct("hybrid", s.hybrid);
  v.Struct("border", s.border);
  v.Double("lost_m00_fraction", s.lost_m00_fraction,
           Range{0, 1, true, true, "must be a number in (0, 1)"});
  v.Int("divergence_frames", s.divergence_frames, 1, INT_MAX);
  v.Struct("weighted", s.weighted);
  v.Bool("intensity_compensation", s.intensity_compensation);
  v.Double("black_level", s.black_level,
           Range{0, 255, false, true, "must be a number of gray levels in [0, 255)"});
}

void Fields(FieldVisitor& v, PhysicsConfig& p) {
  v.Double("timestep", p.timestep, Positive());
  v.Bool("gravity_compensation", p.gravity_compensation);
}

void Fields(FieldVisitor& v, RobotConfig& r) {
  v.Vector("joint_velocity_limit", r.joint_velocity_limit, Positive(), /*scalar_ok=*/true);
  v.Double("damping", r.damping, NonNegative());
}

void Fields(FieldVisitor& v, OutputConfig& o) {
  v.String("dir", o.dir, [](const std::string& dir) {
    return dir.empty() ? "must name a folder, got an empty string" : "";
  });
  v.Int("frame_every", o.frame_every, 0, INT_MAX);
  v.Bool("save_diff", o.save_diff);
  v.Bool("report", o.report);
}

void Fields(FieldVisitor& v, Scenario& s) {
  v.String("name", s.name, [](const std::string& name) {
    return scenario_internal::IsValidName(name)
               ? std::string()
               : "must be a non-empty name of letters, digits, '_', '-' and '.', got " + name;
  });
  v.String("description", s.description);
  v.Path("scene", s.scene);
  v.Path("texture", s.texture);
  v.Struct("camera", s.camera);
  v.Struct("target", s.target);
  v.Struct("desired", s.desired);
  v.Struct("initial", s.initial);
  v.Struct("servo", s.servo);
  v.Map("physics", [&](FieldVisitor& p) {
    Fields(p, s.physics);
    // One camera frame must span at least one physics step.
    p.Check(s.physics.timestep <= 1.0 / s.camera.rate_hz, "timestep",
            "must not exceed one camera frame (1 / camera.rate_hz = " +
                std::to_string(1.0 / s.camera.rate_hz) + " s)");
  });
  v.Struct("robot", s.robot);
  v.Struct("perturbations", s.perturbations);
  v.Struct("output", s.output);
}

}  // namespace pmvs
