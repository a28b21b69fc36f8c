// The paper's law: photometric-moment features s = (xn, yn, an, sx, sy, alpha) (eq. 30, or any
// subset), v = -lambda pinv(L) (s - s*) (eq. 35), on the plain moments of eq. (1), whose L
// (eq. 29) assumes a constant image border. The law itself is control/moment_feature_law.cc.
#include "control/moment_feature_law.h"

namespace pmvs {
namespace {

class MomentsLaw : public MomentFeatureLaw {
 public:
  MomentsLaw(const ServoShared& c, const MomentParams& p) : MomentFeatureLaw(c, p, p.gain) {}

 protected:
  Moments ImageMoments(const GrayImage& image, const Intrinsics& k) const override {
    MomentOptions o;  // I / 255, dA = 1 / (fx fy): m00 is an area on the normalised plane
    o.order = kFeatureMomentOrder;
    return ComputeMoments(image, k, o);
  }
  FeatureInput Jets(const Moments& m, const Plane& plane, double zstar,
                    double area_star) const override {
    return MakeFeatureInput(m, plane, zstar, area_star);
  }
  std::string Phase() const override { return "moments"; }
};

}  // namespace

std::unique_ptr<LawParams> MomentsLawParams() {
  return std::make_unique<LawParamsOf<MomentParams>>();
}

std::unique_ptr<ServoLaw> MakeMomentsLaw(const ServoConfig& config) {
  return std::make_unique<MomentsLaw>(config, config.law_params.Get<MomentParams>());
}

}  // namespace pmvs
