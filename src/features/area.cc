// Photometric area a = m00 and its normalised form an = Z* sqrt(a* / a) (eq. 30). A global
// intensity gain k scales a by k, so an then converges to sqrt(k) Z* (docs/domain.md, "A global
// lighting gain is a depth error").
#include "features/feature.h"

namespace pmvs {

Jet FeatureA(const FeatureInput& in) { return in.m(0, 0); }

Jet FeatureAn(const FeatureInput& in) {
  return Jet(in.zstar * std::sqrt(in.area_star)) * pow(in.m(0, 0), -0.5);
}

}  // namespace pmvs
