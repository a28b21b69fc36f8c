// The `servo` block of a scenario: what every law shares. A law's own parameters (servo.luminance,
// servo.hybrid, servo.weighted) are its block in law_params (control/law_params.h), defined in the
// law's file. Fields (servo_config.cc) describes the keys (docs/schema.md); scenarios/README.md
// documents them.
#pragma once
#include <string>
#include <vector>

#include "control/law_params.h"
#include "features/feature.h"

namespace pmvs {

class FieldVisitor;

// ViSP's vpAdaptiveGain: lambda(x) = (l0 - linf) exp(-l0' x / (l0 - linf)) + linf, x = |e|.
struct AdaptiveGainConfig {
  bool enabled = false;
  double at_zero = 1.666;
  double at_infinity = 0.1666;
  double slope_at_zero = 1.666;
};

struct BorderConfig {
  std::string policy = "warn";  // "warn" or "stop" when the target touches the image border
  int margin_px = 2;
};

struct ServoConfig {
  std::string law = "moments";  // a name in the control laws' registry (law_list.inc)
  std::vector<std::string> features = PaperFeatureNames();  // from the feature registry
  std::vector<std::string> dof = {"vx", "vy", "vz", "wx", "wy", "wz"};
  double gain = 0.5;  // lambda
  AdaptiveGainConfig adaptive_gain;
  std::string interaction = "desired";  // L at "desired", "current", or "mean" of the two
  int max_iterations = 1500;
  double tolerance = 1e-6;       // converged when |s - s*| < tolerance
  double still_velocity = 1e-4;  // |v| below which the camera counts as nearly still
  BorderConfig border;
  double lost_m00_fraction = 0.2;  // target lost when m00 < fraction * m00*
  int divergence_frames = 30;      // frames of growing error before the run is called diverged
  // Moments law: estimate a global intensity gain between the desired and current images (ratio of
  // the 90th percentiles of the non-background pixels) and divide it out before the moments.
  bool intensity_compensation = false;
  // Moment laws: pixels whose 5 x 5 mean is at most black_level gray levels are background and set
  // to 0 before the moments, in I* and I alike (core/dark_background.h). 0 = off.
  double black_level = 0.0;
  // The laws' own blocks, servo.<key> (law_list.inc): read with law_params.Get<TheirStruct>().
  LawParamsSet law_params;
};

void Fields(FieldVisitor& v, AdaptiveGainConfig& g);
void Fields(FieldVisitor& v, BorderConfig& b);
void Fields(FieldVisitor& v, ServoConfig& s);

}  // namespace pmvs
