#include "features/weighted_input.h"

#include <string>

#include "core/error.h"

namespace pmvs {

FeatureInput MakeWeightedFeatureInput(const Moments& mw, const Plane& plane, double zstar,
                                      double area_star, double K) {
  if (mw.order() < kWeightedFeatureMomentOrder) {
    throw MathError("weighted features need weighted moments of order " +
                    std::to_string(kWeightedFeatureMomentOrder) + ", got " +
                    std::to_string(mw.order()));
  }
  if (!(mw(0, 0) > 0)) {
    throw MathError("weighted m00 = " + std::to_string(mw(0, 0)) +
                    ": no intensity under the weight (target lost or black image)");
  }
  const WeightLogGradient g = RadialWeightLogGradient(K);
  FeatureInput in;
  // Jets of order mw.order() - 1 - kWeightExtraOrder (>= 3 for the features).
  in.m = ComputeMomentJets(mw, plane, &g, kWeightExtraOrder);
  in.mu = CentredMomentJets(in.m);
  in.zstar = zstar;
  in.area_star = area_star > 0 ? area_star : mw(0, 0);
  return in;
}

}  // namespace pmvs
