// The `servo` block of a scenario: what every law shares. A law's own parameters (servo.moments,
// servo.luminance, servo.hybrid, servo.weighted, ...), its gain among them, are its block in
// law_params (control/law_params.h), defined in the law's file. Fields (servo_config.cc) describes
// the keys (docs/schema.md); scenarios/README.md documents them.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "control/law_params.h"
#include "features/feature.h"

namespace pmvs {

class FieldVisitor;

// ViSP's vpAdaptiveGain: lambda(x) = (l0 - linf) exp(-l0' x / (l0 - linf)) + linf, x = |e|. It
// replaces the moment laws' gains (servo.moments.gain, servo.weighted.gain) when enabled.
struct AdaptiveGainConfig {
  bool enabled = false;
  double at_zero = 1.666;
  double at_infinity = 0.1666;
  double slope_at_zero = 1.666;
};

// When the target touches the image border: warn (log.csv's border_touch) or stop the run.
enum class BorderPolicy { kWarn, kStop };
const std::vector<std::pair<std::string, BorderPolicy>>& BorderPolicyNames();

struct BorderConfig {
  BorderPolicy policy = BorderPolicy::kWarn;
  int margin_px = 2;
};

// Which interaction matrix a law uses: at the desired pose (the paper's L_s*), at the current one
// (with the simulator's true plane), or the mean of the two. servo.interaction unset: the law's own
// (ServoLaw::InteractionUsed; desired, but mean for dom, whose reference tuning it is).
enum class Interaction { kDesired, kCurrent, kMean };
const std::vector<std::pair<std::string, Interaction>>& InteractionNames();

// Which images' depth is measured instead of modelled by the plane at Z* that the paper assumes
// (docs/domain.md, "Depth"): none, the desired view's (rendered once at teach), the current
// frame's (an RGB-D camera), or both. Each image's interaction matrix takes its own image's depth.
// The value is the model's index in control/depth_list.inc (control/depth_model.h).
enum class DepthMode : int { kPlane = 0 };
const std::vector<std::pair<std::string, DepthMode>>& DepthModeNames();

// When the run loop stops a run (src/loop/stop_policy.h; docs/stop_rules.md). Each rule is
// evidence that the run has ended: arrived (tolerance, settled), cannot see the target (lost,
// plane crossed), is blocked (joint limit) or makes no progress. The windows are counted in the
// law's time constant tau = 1 / lambda (docs/stop_rules.md, "Windows in time constants"), so that
// they judge the law and not its gain or the frame rate; a *_frames key, when set, counts frames
// instead. The two growth rules are the older heuristics, off by default because they stop runs
// that recover.
struct StopConfig {
  // settled: over the last settle_tau time constants the mean |e| of the second half is not
  // settle_fraction below that of the first half, and the camera's net motion over the window
  // (m plus rad) is below settle_motion. 0 = off.
  double settle_tau = 2;
  std::optional<int> settle_frames;
  double settle_fraction = 0.01;
  double settle_motion = 3e-4;
  // stalled: the smallest |e| of the last no_progress_tau time constants is not progress_fraction
  // below the smallest before them (and the run has not settled). 0 = off.
  double no_progress_tau = 5;
  std::optional<int> no_progress_frames;
  double progress_fraction = 0.01;
  // stalled (rule branch_chatter): at least chatter_jumps error jumps (a feature changing branch,
  // ServoCommand::error_jump) within the no-progress window. 0 = off.
  int chatter_jumps = 3;
  // plane_crossed: the optical centre is closer to the target plane than this, or behind it.
  double min_plane_distance_m = 0.01;
  // joint_limit: a joint held at a position limit against the command this many frames in a row
  // (a fact of the robot, counted in frames).
  int joint_limit_frames = 1;
  // diverged (older rules): |e| grew for growth_frames consecutive frames, or exceeded
  // growth_factor times its first value. 0 = off.
  int growth_frames = 0;
  double growth_factor = 0;
};

// What every law shares of the `servo` block: a law's class receives this and its own block
// (control/law_params.h), never the other laws' blocks; its factory (law_list.inc) takes them
// from ServoConfig.
struct ServoShared {
  std::string law = "moments";  // a name in the control laws' registry (law_list.inc)
  std::vector<std::string> features = PaperFeatureNames();  // from the feature registry
  std::vector<std::string> dof = {"vx", "vy", "vz", "wx", "wy", "wz"};
  AdaptiveGainConfig adaptive_gain;
  std::optional<Interaction> interaction;  // unset: the law's own (ServoLaw::InteractionUsed)
  DepthMode depth = DepthMode::kPlane;
  int max_iterations = 1500;
  double tolerance = 1e-6;       // converged when |s - s*| < tolerance
  double still_velocity = 1e-4;  // |v| below which the camera counts as nearly still
  BorderConfig border;
  double lost_m00_fraction = 0.2;  // target lost when m00 < fraction * m00*
  StopConfig stop;
};

// The whole `servo` block: the shared keys and the laws' own blocks, servo.<key>
// (law_list.inc), read with law_params.Get<TheirStruct>().
struct ServoConfig : ServoShared {
  LawParamsSet law_params;
};

void Fields(FieldVisitor& v, AdaptiveGainConfig& g);
void Fields(FieldVisitor& v, BorderConfig& b);
void Fields(FieldVisitor& v, StopConfig& c);
void Fields(FieldVisitor& v, ServoConfig& s);

}  // namespace pmvs
