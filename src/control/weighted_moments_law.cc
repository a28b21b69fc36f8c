// Weighted photometric moments (issue 10): the paper's law (moments_law.cc) on the moments
// m^w_pq = sum x^p y^q w I dA with w = exp(-K r^4), which vanishes at the image border. The
// interaction matrix then needs no constant-border assumption (moments/weighted_moments.h), so
// the target may cross the image border. The features are the usual ones (xn, yn, an, sx, sy,
// alpha) computed from the weighted jets; a* is the desired image's weighted m00.
//
// K: servo.weighted.K, or, when it is 0, K = ln(1e5) / r_in^4 with r_in the inscribed radius of
// the desired image (w = 1e-5 at the edge midpoint nearest the principal point, less elsewhere
// on the border). A partial view is not a lost target: the target is lost only when the weighted
// m00 falls below lost_m00_fraction of the desired one.
#include <algorithm>
#include <cmath>
#include <vector>

#include "control/servo_law.h"
#include "control/twist_solver.h"
#include "core/error.h"
#include "features/feature.h"
#include "features/weighted_input.h"
#include "moments/weighted_moments.h"

namespace pmvs {
namespace {

// As in moments_law.cc: the 90th percentile of the pixels brighter than the background.
double TargetPercentile90(const GrayImage& I) {
  std::vector<float> v;
  v.reserve(I.size());
  const float* p = I.data();
  for (Eigen::Index i = 0; i < I.size(); ++i) {
    if (p[i] > 8.0f) v.push_back(p[i]);
  }
  if (v.empty()) return 0;
  auto nth = v.begin() + static_cast<std::ptrdiff_t>(0.9 * (v.size() - 1));
  std::nth_element(v.begin(), nth, v.end());
  return *nth;
}

class WeightedMomentsLaw : public ServoLaw {
 public:
  explicit WeightedMomentsLaw(const ServoConfig& c) : config_(c), mask_(DofMask(c.dof)) {
    for (const std::string& f : c.features) FindFeature(f);
    if (c.interaction != "desired" && c.interaction != "current" && c.interaction != "mean") {
      throw InputError("servo.interaction: '" + c.interaction +
                       "' is not one of desired, current, mean");
    }
    if (!(c.weighted.K >= 0) || !std::isfinite(c.weighted.K)) {
      throw InputError("servo.weighted.K: must be a finite number >= 0 (0 = automatic)");
    }
  }

  void Teach(const GrayImage& desired, const Intrinsics& k, const Plane& plane) override {
    zstar_ = 1 / plane.C;
    K_ = config_.weighted.K > 0
             ? config_.weighted.K
             : AutoWeightK(k, static_cast<int>(desired.cols()), static_cast<int>(desired.rows()));
    const Moments m = ComputeWeightedMoments(desired, k, MomentOpts(), K_);
    if (config_.intensity_compensation) p90_star_ = TargetPercentile90(desired);
    if (!(m(0, 0) > 0)) {
      throw MathError("the desired image has no intensity under the weight (weighted m00 = 0)");
    }
    area_star_ = m(0, 0);
    s_star_ = StackFeatures(config_.features,
                            MakeWeightedFeatureInput(m, plane, zstar_, area_star_, K_));
  }

  ServoCommand Step(const ServoFrame& f) override {
    ServoCommand out;
    out.tolerance = config_.tolerance;
    GrayImage scaled;
    const GrayImage* image = f.image;
    if (config_.intensity_compensation) {
      const double p90 = TargetPercentile90(*f.image);
      if (p90 > 0 && p90_star_ > 0) {
        scaled = *f.image * static_cast<float>(p90_star_ / p90);
        image = &scaled;
      }
    }
    const Moments m = ComputeWeightedMoments(*image, f.k, MomentOpts(), K_);
    out.m00 = m(0, 0);
    out.s_star = s_star_.s;
    if (!(m(0, 0) >= config_.lost_m00_fraction * area_star_)) {
      out.status = LawStatus::kTargetLost;
      out.message = "weighted m00 = " + std::to_string(m(0, 0)) + " < " +
                    std::to_string(config_.lost_m00_fraction) + " weighted m00*";
      return out;
    }
    const bool need_current = config_.interaction != "desired";
    const Plane plane = need_current && f.true_plane ? *f.true_plane : Plane{0, 0, 1 / zstar_};
    const FeatureVector s = StackFeatures(
        config_.features, MakeWeightedFeatureInput(m, plane, zstar_, area_star_, K_));
    out.s = s.s;
    out.e = FeatureError(s, s_star_);
    out.error_norm = out.e.norm();
    Eigen::MatrixXd L = s_star_.L;
    if (config_.interaction == "current") L = s.L;
    if (config_.interaction == "mean") L = 0.5 * (s.L + s_star_.L);
    if (!out.e.allFinite() || !L.allFinite()) {
      out.status = LawStatus::kNonFinite;
      out.message = "non-finite features or interaction matrix";
      return out;
    }
    const TwistSolution sol = SolveTwist(L, out.e, mask_, ServoGain(config_, out.error_norm));
    out.condition = sol.condition;
    if (sol.singular) {
      out.status = LawStatus::kSingular;
      out.message = "interaction matrix singular (condition " + std::to_string(sol.condition) + ")";
      return out;
    }
    out.v = sol.v;
    out.phase = "weighted_moments";
    return out;
  }

  std::vector<std::string> FeatureNames() const override { return config_.features; }

  nlohmann::json Summary() const override {
    return {{"weight", "exp(-K r^4)"},
            {"K", K_},
            {"K_auto", config_.weighted.K == 0},
            {"m00_star", area_star_}};
  }

 private:
  static MomentOptions MomentOpts() {
    MomentOptions o;
    o.order = kWeightedFeatureMomentOrder;
    return o;
  }

  ServoConfig config_;
  std::array<bool, 6> mask_;
  double zstar_ = 1, area_star_ = 0, p90_star_ = 0, K_ = 0;
  FeatureVector s_star_;
};

}  // namespace

std::unique_ptr<ServoLaw> MakeWeightedMomentsLaw(const ServoConfig& config) {
  return std::make_unique<WeightedMomentsLaw>(config);
}

}  // namespace pmvs
