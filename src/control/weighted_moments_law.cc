// Weighted photometric moments (docs/weighted_moments.md): the paper's law (moments_law.cc) on the
// moments m^w_pq = sum x^p y^q w I dA with w = exp(-K r^4), which vanishes at the image border. The
// interaction matrix then needs no constant-border assumption (moments/weighted_moments.h), so the
// target may cross the image border. The features are the usual ones (xn, yn, an, sx, sy, alpha)
// computed from the weighted jets; a* is the desired image's weighted m00.
//
// K: servo.weighted.K, or, when it is 0, K = ln(1 / border_weight) / r_in^4 with r_in the
// inscribed radius of the desired image: w = servo.weighted.border_weight (0.05) at the edge
// midpoint nearest the principal point, less elsewhere on the border. 0.05 is the measured
// trade-off between the convergence domain and the border crossing (docs/weighted_moments.md,
// "Tuning"); the finite-difference tests use 1e-5, where L is exact to 1e-3. The target is lost when what the camera sees of it, the unweighted m00, falls
// below lost_m00_fraction of the taught image's: not when the weight hides it (docs/weighted_moments.md,
// "Target loss").
#include <cmath>

#include "control/moment_feature_law.h"
#include "core/error.h"
#include "features/weighted_input.h"
#include "moments/weighted_moments.h"
#include "schema/fields.h"

namespace pmvs {
namespace {

// servo.weighted: K = 0 means automatic (above; docs/weighted_moments.md); the law's lambda.
struct WeightedParams {
  double K = 0.0;
  double border_weight = 0.05;
  double gain = 0.5;
};

void Fields(FieldVisitor& v, WeightedParams& w) {
  v.Double("K", w.K, NonNegative());
  v.Double("border_weight", w.border_weight, Range{0, 1, true, true, "must be a number in (0, 1)"});
  v.Double("gain", w.gain, Positive());
}

class WeightedMomentsLaw : public MomentFeatureLaw {
 public:
  // The moment features' block (servo.moments) and its own (servo.weighted).
  WeightedMomentsLaw(const ServoShared& c, const MomentParams& moments, const WeightedParams& p)
      : MomentFeatureLaw(c, moments, p.gain), p_(p) {}

  nlohmann::json Summary() const override {
    nlohmann::json j = MomentFeatureLaw::Summary();
    j.update({{"weight", "exp(-K r^4)"}, {"K", K_}, {"K_auto", p_.K == 0}, {"border_weight", p_.K == 0 ? p_.border_weight : NAN}, {"m00_star", area_star()}});
    return j;
  }

 protected:
  void Configure(const GrayImage& desired, const Intrinsics& k) override {
    K_ = p_.K > 0
             ? p_.K
             : AutoWeightK(k, static_cast<int>(desired.cols()), static_cast<int>(desired.rows()),
                           p_.border_weight);
  }
  Moments ImageMoments(const GrayImage& image, const Intrinsics& k) const override {
    MomentOptions o;
    o.order = kWeightedFeatureMomentOrder;
    return ComputeWeightedMoments(image, k, o, K_);
  }
  FeatureInput Jets(const Moments& m, const Plane& plane, double zstar,
                    double area_star) const override {
    return MakeWeightedFeatureInput(m, plane, zstar, area_star, K_);
  }
  std::string Phase() const override { return "weighted_moments"; }
  double DenseWeightK() const override { return K_; }
  double VisibleArea(const GrayImage& image, const Intrinsics& k, const Moments&) const override {
    MomentOptions o;
    o.order = 0;
    return ComputeMoments(image, k, o)(0, 0);
  }

 private:
  WeightedParams p_;
  double K_ = 0;
};

}  // namespace

std::unique_ptr<LawParams> WeightedMomentsLawParams() {
  return std::make_unique<LawParamsOf<WeightedParams>>();
}

std::unique_ptr<ServoLaw> MakeWeightedMomentsLaw(const ServoConfig& config) {
  return std::make_unique<WeightedMomentsLaw>(config, config.law_params.Get<MomentParams>(),
                                              config.law_params.Get<WeightedParams>());
}

}  // namespace pmvs
