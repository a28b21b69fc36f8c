// Centre of gravity and its normalised form (eq. 30): xg = m10 / m00, yg = m01 / m00,
// xn = xg an, yn = yg an.
#include "features/feature.h"

namespace pmvs {

Jet FeatureAn(const FeatureInput& in);

Jet FeatureXg(const FeatureInput& in) { return in.m(1, 0) / in.m(0, 0); }
Jet FeatureYg(const FeatureInput& in) { return in.m(0, 1) / in.m(0, 0); }
Jet FeatureXn(const FeatureInput& in) { return FeatureXg(in) * FeatureAn(in); }
Jet FeatureYn(const FeatureInput& in) { return FeatureYg(in) * FeatureAn(in); }

}  // namespace pmvs
