// What the moment laws share (moments_law.cc, weighted_moments_law.cc): features s from moment
// jets, s* from the taught image, v = -lambda pinv(L) (s - s*) (eq. 35) with L at the desired pose
// (the paper's L_s*), at the current one (the simulator's true plane) or their mean; the optional
// black level (core/dark_background.h) and global-gain compensation; target lost when
// m00 < lost_m00_fraction m00*. A subclass says only which moments and which jets.
#pragma once
#include <array>
#include <cmath>
#include <string>

#include "control/servo_law.h"
#include "features/feature.h"
#include "moments/moments.h"

namespace pmvs {

class FieldVisitor;

// Alpha over the full circle with signs judged on dimensionless moments (full_turn), or on ViSP
// 3.5's absolute threshold (full_turn_visp), or on a half turn as the paper's eq. (31) gives it
// (half_turn); docs/alpha_full_turn.md.
enum class AlphaMode { kFullTurn, kFullTurnVisp, kHalfTurn };
const std::vector<std::pair<std::string, AlphaMode>>& AlphaModeNames();

// servo.moments: the moment laws' own keys (moments, weighted_moments and the hybrid law's moment
// phase read them; scenarios/README.md), and the moments law's gain (the hybrid law's moment phase
// too; weighted_moments has its own, servo.weighted.gain).
struct MomentParams {
  AlphaMode alpha = AlphaMode::kFullTurn;
  // Estimate a global intensity gain between the desired and current images (ratio of the 90th
  // percentiles of the non-background pixels) and divide it out before the moments.
  bool intensity_compensation = false;
  // Pixels whose 5 x 5 mean is at most black_level gray levels are background and set to 0 before
  // the moments, in I* and I alike (core/dark_background.h). 0 = off.
  double black_level = 0.0;
  double gain = 0.5;  // lambda in v = -lambda pinv(L) (s - s*) (eq. 35)
};
void Fields(FieldVisitor& v, MomentParams& p);

class MomentFeatureLaw : public ServoLaw {
 public:
  // gain: the law's lambda (servo.moments.gain or servo.weighted.gain), unless the adaptive gain
  // is enabled.
  // The shared keys, the moment features' block (servo.moments: alpha, black level, ...) and the
  // law's gain.
  MomentFeatureLaw(const ServoShared& c, const MomentParams& p, double gain);
  void Teach(const GrayImage& desired, const Intrinsics& k, const TaughtDepth& depth) final;
  ServoCommand Step(const ServoFrame& f) final;
  std::vector<std::string> FeatureNames() const final { return config_.features; }
  nlohmann::json Summary() const override;
  std::vector<std::string> Warnings() const override { return warnings_; }
  // With full-turn alpha: what decided its branch at each frame (docs/alpha_full_turn.md).
  std::vector<std::string> DiagnosticNames() const override;
  Eigen::MatrixXd InteractionMatrix() const override { return L_; }
  DepthNeeds DepthNeeded() const override { return DepthNeedsOf(config_.depth, interaction_); }
  // servo.interaction, desired when unset.
  std::optional<Interaction> InteractionUsed() const override { return interaction_; }
  // The law's gain, or the adaptive gain's at_infinity.
  std::optional<double> TimeConstantGain() const override;

 protected:
  // Called once at teach time, before any moments (e.g. to size a weight to the image).
  virtual void Configure(const GrayImage& desired, const Intrinsics& k) {}
  virtual Moments ImageMoments(const GrayImage& image, const Intrinsics& k) const = 0;
  virtual FeatureInput Jets(const Moments& m, const Plane& plane, double zstar,
                            double area_star) const = 0;
  virtual std::string Phase() const = 0;
  // The weight's K of the dense form (features/dense_moment_jets.h): 0 for unweighted moments.
  virtual double DenseWeightK() const { return 0; }
  // The target's area in view, for the target-lost test (servo.lost_m00_fraction against the
  // taught image's): m00 of the law's own moments, unless they weight the image.
  virtual double VisibleArea(const GrayImage& image, const Intrinsics& k, const Moments& m) const {
    return m(0, 0);
  }

  const ServoShared& config() const { return config_; }
  double area_star() const { return area_star_; }

 private:
  ServoShared config_;
  MomentParams p_;
  std::array<bool, 6> mask_;
  double gain_;
  Interaction interaction_;
  // Builds the features' input with the law's taught state (full-turn alpha's reference).
  FeatureInput Input(const Moments& m, const Plane& plane) const;
  // The same with the dense jets of `image` (whose moments m are) at the depth zi
  // (servo.depth other than plane).
  FeatureInput DenseInput(const Moments& m, const GrayImage& image, const Intrinsics& k,
                          const InverseDepth& zi) const;
  // s* with L at the desired image on the desired view's depth map (servo.depth desired or mean).
  void DesiredFeatures();

  double zstar_ = 1, area_star_ = 0, visible_star_ = 0, p90_star_ = 0;
  Eigen::MatrixXd L_;  // the last Step's interaction matrix
  int alpha_index_ = -1;            // alpha's row in s, or -1
  double last_alpha_error_ = NAN;   // e_alpha of the previous frame (NaN before the first)
  std::optional<AlphaReference> alpha_reference_;  // full-turn alpha: of the taught image
  // The alpha rule in use: servo.moments.alpha, or half_turn when the taught image cannot pick a branch.
  std::string alpha_effective_;
  std::vector<std::string> warnings_;
  FeatureVector s_star_;
  GrayImage desired_;  // the taught image as the moments take it (after the black level)
  Intrinsics k_;
  Moments m_star_;
  Plane plane_;
  DepthImage desired_depth_;  // servo.depth desired or mean
};

// servo.moments.intensity_compensation: the 90th percentile of the pixels brighter than the background
// (> 8 gray levels), a robust measure of the target's brightness; 0 when there are none.
double TargetPercentile90(const GrayImage& I);

}  // namespace pmvs
