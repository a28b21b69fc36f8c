// The schema of the `servo` block (docs/schema.md): the keys every law shares, then each law's own
// block (law_params.cc).
#include "control/servo_config.h"

#include "control/depth_model.h"

#include <climits>
#include <string>

#include "control/servo_law.h"
#include "schema/fields.h"

namespace pmvs {
namespace {

const std::vector<std::string> kDof = {"vx", "vy", "vz", "wx", "wy", "wz"};

}  // namespace

void Fields(FieldVisitor& v, AdaptiveGainConfig& g) {
  v.Bool("enabled", g.enabled);
  v.Double("at_zero", g.at_zero, Positive());
  v.Double("at_infinity", g.at_infinity, Positive());
  v.Double("slope_at_zero", g.slope_at_zero, Positive());
  v.Check(g.at_zero >= g.at_infinity, "at_zero",
          "must be at least at_infinity (" + std::to_string(g.at_infinity) + ")");
}

const std::vector<std::pair<std::string, BorderPolicy>>& BorderPolicyNames() {
  static const std::vector<std::pair<std::string, BorderPolicy>> names = {
      {"warn", BorderPolicy::kWarn}, {"stop", BorderPolicy::kStop}};
  return names;
}

const std::vector<std::pair<std::string, Interaction>>& InteractionNames() {
  static const std::vector<std::pair<std::string, Interaction>> names = {
      {"desired", Interaction::kDesired},
      {"current", Interaction::kCurrent},
      {"mean", Interaction::kMean}};
  return names;
}

const std::vector<std::pair<std::string, DepthMode>>& DepthModeNames() {
  static const std::vector<std::pair<std::string, DepthMode>> names = [] {
    std::vector<std::pair<std::string, DepthMode>> out;
    const std::vector<DepthModelInfo>& models = DepthModelRegistry();
    for (size_t i = 0; i < models.size(); ++i) {
      out.push_back({models[i].name, static_cast<DepthMode>(i)});
    }
    return out;
  }();
  return names;
}

void Fields(FieldVisitor& v, BorderConfig& b) {
  v.Enum("policy", b.policy, BorderPolicyNames());
  v.Int("margin_px", b.margin_px, 0, INT_MAX);
}

void Fields(FieldVisitor& v, StopConfig& c) {
  const Range fraction{0, 1, true, true, "must be a number in (0, 1)"};
  v.Double("settle_tau", c.settle_tau, NonNegative());
  v.Int("settle_frames", c.settle_frames, 0, INT_MAX);
  v.Double("settle_fraction", c.settle_fraction, fraction);
  v.Double("settle_motion", c.settle_motion, Positive());
  v.Double("no_progress_tau", c.no_progress_tau, NonNegative());
  v.Int("no_progress_frames", c.no_progress_frames, 0, INT_MAX);
  v.Double("progress_fraction", c.progress_fraction, fraction);
  v.Int("chatter_jumps", c.chatter_jumps, 0, INT_MAX);
  v.Double("min_plane_distance_m", c.min_plane_distance_m, NonNegative());
  v.Int("joint_limit_frames", c.joint_limit_frames, 1, INT_MAX);
  v.Int("growth_frames", c.growth_frames, 0, INT_MAX);
  v.Double("growth_factor", c.growth_factor, NonNegative());
}

void Fields(FieldVisitor& v, ServoConfig& s) {
  v.OneOf("law", s.law, ServoLawNames());  // runtime laws too (servo_law.h)
  v.NameList("features", s.features, FeatureNames());
  v.NameList("dof", s.dof, kDof);
  v.Struct("adaptive_gain", s.adaptive_gain);
  v.Enum("interaction", s.interaction, InteractionNames());
  v.Enum("depth", s.depth, DepthModeNames());
  // The laws of law_list.inc all follow servo.depth; a runtime (Python) law gets no depth map.
  v.Check(s.depth == DepthMode::kPlane || !IsRuntimeLaw(s.law), "depth",
          "must be plane for law " + s.law + ", which takes no depth map");
  v.Int("max_iterations", s.max_iterations, 1, INT_MAX);
  v.Double("tolerance", s.tolerance, Positive());
  v.Double("still_velocity", s.still_velocity, Positive());
  v.Struct("border", s.border);
  v.Double("lost_m00_fraction", s.lost_m00_fraction,
           Range{0, 1, true, true, "must be a number in (0, 1)"});
  v.Struct("stop", s.stop);
  s.law_params.Describe(v);
}

}  // namespace pmvs
