// Invariants for the out-of-plane rotations, eqs. (32)-(34), with the signs of ViSP's
// vpMomentCInvariant (the paper's extracted text lost them; docs/domain.md, "Where the paper's
// text is wrong"):
//   sx = (c2 c3 + s2 s3) / K,  sy = (s2 c3 - c2 s3) / K,  K = I1 I3^(3/2) / sqrt(a),
//   c1 = mu20 - mu02, s1 = 2 mu11, c2 = mu03 - 3 mu21, s2 = mu30 - 3 mu12,
//   c3 = c1^2 - s1^2, s3 = 2 s1 c1, I1 = c1^2 + s1^2, I2 = c2^2 + s2^2, I3 = mu20 + mu02.
// And ViSP's Px = I1 / I3^2, Py = a I2 / I3^3 (vpMomentCInvariant::getPx, getPy).
#include "features/feature.h"

namespace pmvs {
namespace {

struct CTerms {
  Jet c2, s2, c3, s3, I1, I2, I3, a;
};

CTerms Terms(const FeatureInput& in) {
  const MomentJets& mu = in.mu;
  CTerms t;
  const Jet c1 = mu(2, 0) - mu(0, 2);
  const Jet s1 = Jet(2.0) * mu(1, 1);
  t.c2 = mu(0, 3) - Jet(3.0) * mu(2, 1);
  t.s2 = mu(3, 0) - Jet(3.0) * mu(1, 2);
  t.c3 = c1 * c1 - s1 * s1;
  t.s3 = Jet(2.0) * s1 * c1;
  t.I1 = c1 * c1 + s1 * s1;
  t.I2 = t.c2 * t.c2 + t.s2 * t.s2;
  t.I3 = mu(2, 0) + mu(0, 2);
  t.a = in.m(0, 0);
  return t;
}

Jet K(const CTerms& t) { return t.I1 * pow(t.I3, 1.5) / sqrt(t.a); }

}  // namespace

Jet FeatureSx(const FeatureInput& in) {
  const CTerms t = Terms(in);
  return (t.c2 * t.c3 + t.s2 * t.s3) / K(t);
}

Jet FeatureSy(const FeatureInput& in) {
  const CTerms t = Terms(in);
  return (t.s2 * t.c3 - t.c2 * t.s3) / K(t);
}

Jet FeaturePx(const FeatureInput& in) {
  const CTerms t = Terms(in);
  return t.I1 / (t.I3 * t.I3);
}

Jet FeaturePy(const FeatureInput& in) {
  const CTerms t = Terms(in);
  return t.a * t.I2 / (t.I3 * t.I3 * t.I3);
}

}  // namespace pmvs
