// Moment-based visual features (section III). A feature is a pure function of the moment jets:
// it returns its value s and its interaction row L together, as one Jet. Features are listed in
// features/feature_list.inc; adding one is one file, one line there and one test.
#pragma once
#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/intrinsics.h"
#include "moments/jet.h"
#include "moments/moment_jets.h"
#include "moments/moments.h"

namespace pmvs {

// How full-turn alpha decides that a third-order moment carries a sign (docs/alpha_full_turn.md,
// "The threshold"): on the dimensionless moments mu_pq / (m00 sigma^3), sigma^2 = (mu20 + mu02) /
// m00, which do not change when the image brightens or grows (kScaled), or on the moments
// themselves against ViSP 3.5's fixed 1e-6 (kVisp, servo.moments.alpha: full_turn_visp).
enum class AlphaThreshold { kScaled, kVisp };

// What full-turn alpha keeps of the taught image: its half-turn alpha and its third-order centred
// moments (mu30, mu21, mu12, mu03), the reference ViSP's vpMomentAlpha takes, and the image's
// photometric area m00 and spread (mu20 + mu02) / m00, which make the moments dimensionless.
struct AlphaReference {
  double alpha = 0;
  std::array<double, 4> mu3{};
  double m00 = 0, spread = 0;
  AlphaThreshold threshold = AlphaThreshold::kScaled;
  // False when every reference moment is below the threshold (a centrally symmetric target, or
  // one too small in the image): the reference cannot pick a branch, and alpha must then stay
  // half turn, its error wrapped modulo pi (docs/alpha_full_turn.md, "A reference without a
  // sign").
  bool CanPickBranch() const;
  // The reference moments as the threshold reads them (dimensionless for kScaled).
  std::array<double, 4> Judged() const;
};

// The dimensionless threshold of AlphaThreshold::kScaled (docs/alpha_full_turn.md).
constexpr double kAlphaSignThreshold = 4e-3;
// ViSP 3.5's vpMomentAlpha threshold, on moments in ViSP's units (I / 255, pixel area 1/(fx fy)).
constexpr double kAlphaSignThresholdVisp = 1e-6;

// Everything a moment feature may read. m and mu hold orders 0..3 as jets.
struct FeatureInput {
  MomentJets m{0};       // raw moments m_pq with L_mpq (eq. 29)
  MomentJets mu{0};      // centred moments mu_pq
  double zstar = 1;      // Z*, the desired depth (eq. 30)
  double area_star = 0;  // a* = m00 of the desired image (eq. 30); 0 means use this image's own
  // Full-turn alpha (docs/alpha_full_turn.md): the taught image's orientation. Unset = half
  // turn, alpha on (-pi/2, pi/2] as eq. (31) gives it.
  std::optional<AlphaReference> alpha_reference;
  bool full_turn() const { return alpha_reference.has_value(); }
};

// The raw-moment order features need: third-order centred moments (sx, sy, alpha's sign), plus
// one order for the interaction matrices.
constexpr int kFeatureMomentOrder = 4;

// Builds the jets from moments of order >= kFeatureMomentOrder. Throws MathError when m00 <= 0.
FeatureInput MakeFeatureInput(const Moments& m, const Plane& plane, double zstar, double area_star);

using FeatureFn = Jet (*)(const FeatureInput&);

struct FeatureInfo {
  std::string name;
  FeatureFn fn;
  bool is_angle;  // errors are wrapped: period pi (alpha, eq. 31), 2 pi with full-turn alpha
};

// Every registered feature, in the order of feature_list.inc.
const std::vector<FeatureInfo>& FeatureRegistry();
// Throws InputError naming the unknown feature and the known ones.
const FeatureInfo& FindFeature(const std::string& name);
// The registered names, in registry order.
std::vector<std::string> FeatureNames();
// The paper's feature vector s = (xn, yn, an, sx, sy, alpha) (eq. 30): servo.features' default and
// the features `pmvs moments` prints.
const std::vector<std::string>& PaperFeatureNames();

// The stacked features of eq. (30) for any subset: s (k) and L_s (k x 6).
struct FeatureVector {
  std::vector<std::string> names;
  Eigen::VectorXd s;
  Eigen::MatrixXd L;
  std::vector<double> period;  // per entry: 0, or the period errors are wrapped to
};
FeatureVector StackFeatures(const std::vector<std::string>& names, const FeatureInput& in);

// The reference of full-turn alpha, from the taught image's moments.
AlphaReference MakeAlphaReference(const FeatureInput& taught,
                                  AlphaThreshold threshold = AlphaThreshold::kScaled);

// What decided full-turn alpha's branch for one image (docs/alpha_full_turn.md): the threshold
// and the moments it judged, dimensionless for kScaled. other_branch is FeatureAlpha's choice.
struct AlphaBranchTrace {
  double threshold = 0;
  std::array<double, 4> turned{}, reference{};
  bool other_branch = false;
};
AlphaBranchTrace TraceAlphaBranch(const FeatureInput& in);

// s - s*, with angle features wrapped to their period.
Eigen::VectorXd FeatureError(const FeatureVector& s, const FeatureVector& s_star);

}  // namespace pmvs
