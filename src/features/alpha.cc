// Orientation of the intensity distribution, eq. (31) corrected (docs/domain.md, "Where the
// paper's text is wrong"): the denominator is mu20 - mu02, not mu20 + mu02 as the text prints.
// ViSP's vpMomentAlpha uses this form.
// Half turn: alpha on (-pi/2, pi/2], errors modulo pi, so a rotation about the optical axis beyond
// 90 degrees reads as its complement the other way round.
// Full turn (FeatureInput::alpha_reference set, docs/alpha_full_turn.md): the rule of ViSP 3.5's
// vpMomentAlpha with a reference. The current third-order centred moments are turned back by
// alpha - alpha_ref; a pi turn flips the sign of every third-order moment, so when one of them
// has the opposite sign of the taught image's (both above the threshold), alpha is taken on the
// other branch, alpha +- pi. Alpha then lies on (-pi, pi], errors modulo 2 pi. The added pi is a
// constant, so L_alpha is the same on both branches. The threshold is judged on dimensionless
// moments mu_pq / (m00 sigma^3), which neither brightness nor the target's size in the image
// change (docs/alpha_full_turn.md, "The threshold"), or, for servo.moments.alpha: full_turn_visp, on the
// moments themselves against ViSP's fixed 1e-6.
#include <cmath>

#include "features/feature.h"

namespace pmvs {
namespace {

double HalfTurnAlpha(const FeatureInput& in) {
  const MomentJets& mu = in.mu;
  return 0.5 * std::atan2(2.0 * mu(1, 1).v, mu(2, 0).v - mu(0, 2).v);
}

double Spread(const MomentJets& mu) { return (mu(2, 0).v + mu(0, 2).v) / mu(0, 0).v; }

// The divisor that makes third-order moments dimensionless: m00 sigma^3. An image brightened by
// g and grown by k has mu_pq scaled by g k^(p+q+2), third-order moments by g k^5, and m00 sigma^3
// by g k^2 k^3: their ratio does not change.
double Mu3Scale(double m00, double spread) {
  return m00 > 0 && spread > 0 ? m00 * spread * std::sqrt(spread) : NAN;
}

double Threshold(AlphaThreshold t) {
  return t == AlphaThreshold::kVisp ? kAlphaSignThresholdVisp : kAlphaSignThreshold;
}

// (mu30, mu21, mu12, mu03) of the image seen in coordinates turned by angle d:
// x' = cos(d) x + sin(d) y, y' = -sin(d) x + cos(d) y.
std::array<double, 4> TurnedMu3(const MomentJets& mu, double d) {
  const double c = std::cos(d), s = std::sin(d);
  const double m30 = mu(3, 0).v, m21 = mu(2, 1).v, m12 = mu(1, 2).v, m03 = mu(0, 3).v;
  return {c * c * c * m30 + 3 * c * c * s * m21 + 3 * c * s * s * m12 + s * s * s * m03,
          -c * c * s * m30 + (c * c * c - 2 * c * s * s) * m21 + (2 * c * c * s - s * s * s) * m12 +
              c * s * s * m03,
          c * s * s * m30 + (s * s * s - 2 * c * c * s) * m21 + (c * c * c - 2 * c * s * s) * m12 +
              c * c * s * m03,
          -s * s * s * m30 + 3 * s * s * c * m21 - 3 * s * c * c * m12 + c * c * c * m03};
}

// The branch test of one image against the reference (false in half turn).
AlphaBranchTrace Trace(const FeatureInput& in) {
  AlphaBranchTrace t;
  if (!in.full_turn()) return t;
  const AlphaReference& ref = *in.alpha_reference;
  t.threshold = Threshold(ref.threshold);
  t.reference = ref.Judged();
  t.turned = TurnedMu3(in.mu, HalfTurnAlpha(in) - ref.alpha);
  if (ref.threshold == AlphaThreshold::kScaled) {
    const double scale = Mu3Scale(in.mu(0, 0).v, Spread(in.mu));
    for (double& x : t.turned) x /= scale;
  }
  if (!ref.CanPickBranch()) return t;
  for (int i = 0; i < 4; ++i) {
    if (std::abs(t.turned[i]) > t.threshold && std::abs(t.reference[i]) > t.threshold &&
        t.turned[i] * t.reference[i] < 0) {
      t.other_branch = true;
    }
  }
  return t;
}

}  // namespace

std::array<double, 4> AlphaReference::Judged() const {
  std::array<double, 4> out = mu3;
  if (threshold == AlphaThreshold::kScaled) {
    const double scale = Mu3Scale(m00, spread);
    for (double& x : out) x /= scale;
  }
  return out;
}

bool AlphaReference::CanPickBranch() const {
  const double t = Threshold(threshold);
  for (double r : Judged()) {
    if (std::abs(r) > t) return true;  // NaN (no reference moments) compares false
  }
  return false;
}

AlphaReference MakeAlphaReference(const FeatureInput& taught, AlphaThreshold threshold) {
  const MomentJets& mu = taught.mu;
  AlphaReference ref;
  ref.alpha = HalfTurnAlpha(taught);
  ref.mu3 = {mu(3, 0).v, mu(2, 1).v, mu(1, 2).v, mu(0, 3).v};
  ref.m00 = mu(0, 0).v;
  ref.spread = Spread(mu);
  ref.threshold = threshold;
  return ref;
}

AlphaBranchTrace TraceAlphaBranch(const FeatureInput& in) { return Trace(in); }

Jet FeatureAlpha(const FeatureInput& in) {
  const MomentJets& mu = in.mu;
  Jet alpha = Jet(0.5) * atan2(Jet(2.0) * mu(1, 1), mu(2, 0) - mu(0, 2));
  if (Trace(in).other_branch) alpha.v += alpha.v < 0 ? M_PI : -M_PI;
  return alpha;
}

}  // namespace pmvs
