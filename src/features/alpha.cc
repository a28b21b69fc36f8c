// Orientation of the intensity distribution, eq. (31) corrected (docs/domain.md, "Where the paper's
// text is wrong"): the denominator is mu20 - mu02, not mu20 + mu02 as the text prints. ViSP's
// vpMomentAlpha uses this form. Values lie in (-pi/2, pi/2]; errors are wrapped modulo pi
// (FeatureError).
#include "features/feature.h"

namespace pmvs {

Jet FeatureAlpha(const FeatureInput& in) {
  const MomentJets& mu = in.mu;
  return Jet(0.5) * atan2(Jet(2.0) * mu(1, 1), mu(2, 0) - mu(0, 2));
}

}  // namespace pmvs
