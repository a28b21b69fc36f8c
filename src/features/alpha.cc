// Orientation of the intensity distribution, eq. (31) corrected (docs/domain.md, "Where the
// paper's text is wrong"): the denominator is mu20 - mu02, not mu20 + mu02 as the text prints.
// ViSP's vpMomentAlpha uses this form.
// Half turn (the default): alpha on (-pi/2, pi/2], errors modulo pi, so a rotation about the
// optical axis beyond 90 degrees reads as its complement the other way round.
// Full turn (FeatureInput::alpha_reference set, docs/alpha_full_turn.md): the rule of ViSP 3.5's
// vpMomentAlpha with a reference. The current third-order centred moments are turned back by
// alpha - alpha_ref; a pi turn flips the sign of every third-order moment, so when one of them
// has the opposite sign of the taught image's (both above the threshold), alpha is taken on the
// other branch, alpha +- pi. Alpha then lies on (-pi, pi], errors modulo 2 pi. The added pi is a
// constant, so L_alpha is the same on both branches. ViSP's threshold holds for the taught
// image; for the current one it is scaled as a third-order moment scales when the image only
// brightens or grows (docs/alpha_full_turn.md, "The threshold").
#include <cmath>

#include "features/feature.h"

namespace pmvs {
namespace {

// ViSP's symmetry threshold on third-order moments, in the units both libraries use (I / 255,
// pixel area 1 / (fx fy)): a moment of the taught image this small carries no sign.
constexpr double kMu3Threshold = 1e-6;

double HalfTurnAlpha(const FeatureInput& in) {
  const MomentJets& mu = in.mu;
  return 0.5 * std::atan2(2.0 * mu(1, 1).v, mu(2, 0).v - mu(0, 2).v);
}

double Spread(const MomentJets& mu) { return (mu(2, 0).v + mu(0, 2).v) / mu(0, 0).v; }

// The threshold for the current image. An image brightened by g and grown by k (spread k^2)
// has mu_pq scaled by g k^(p+q+2): third-order moments by g k^5 = (m00 / m00*) k^3. The
// threshold follows, so that a far view, whose third-order moments are (Z*/Z)^5 of the taught
// ones, is judged on the same scale as the taught image.
double CurrentThreshold(const MomentJets& mu, const AlphaReference& ref) {
  if (!(ref.m00 > 0 && ref.spread > 0 && mu(0, 0).v > 0)) return kMu3Threshold;
  const double k2 = Spread(mu) / ref.spread;
  if (!(k2 > 0)) return kMu3Threshold;
  return kMu3Threshold * (mu(0, 0).v / ref.m00) * k2 * std::sqrt(k2);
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

// Full-turn alpha takes the other branch, alpha +- pi, for this image (false in half turn).
bool OtherBranch(const FeatureInput& in) {
  if (!in.full_turn()) return false;
  const AlphaReference& ref = *in.alpha_reference;
  bool symmetric = true;  // a reference without third-order moments cannot pick a branch
  for (double r : ref.mu3) symmetric = symmetric && std::abs(r) <= kMu3Threshold;
  if (symmetric) return false;
  const std::array<double, 4> turned = TurnedMu3(in.mu, HalfTurnAlpha(in) - ref.alpha);
  const double threshold = CurrentThreshold(in.mu, ref);
  for (int i = 0; i < 4; ++i) {
    if (std::abs(turned[i]) > threshold && std::abs(ref.mu3[i]) > kMu3Threshold &&
        turned[i] * ref.mu3[i] < 0) {
      return true;
    }
  }
  return false;
}

}  // namespace

AlphaReference MakeAlphaReference(const FeatureInput& taught) {
  const MomentJets& mu = taught.mu;
  return {HalfTurnAlpha(taught), {mu(3, 0).v, mu(2, 1).v, mu(1, 2).v, mu(0, 3).v}, mu(0, 0).v,
          Spread(mu)};
}

Jet FeatureAlpha(const FeatureInput& in) {
  const MomentJets& mu = in.mu;
  Jet alpha = Jet(0.5) * atan2(Jet(2.0) * mu(1, 1), mu(2, 0) - mu(0, 2));
  if (OtherBranch(in)) alpha.v += alpha.v < 0 ? M_PI : -M_PI;
  return alpha;
}

}  // namespace pmvs
