// Discrete orthogonal moments as the features (Chen, Meng, Liu, "Direct visual servoing based on
// discrete orthogonal moments", arXiv 2304.14012, 2023; the moments and their interaction matrix:
// features/orthogonal_moments.h): s = the moments phi_nm, n + m <= order, of the current image,
// s* those of the taught image in the same basis, v = -lambda pinv(L) (s - s*) with L at the
// desired pose, the current one or their mean (servo.interaction; unset, the mean: the paper's,
// with the current depth from an RGB-D camera, here the simulator's plane).
// The paper's strategies (docs/direct_laws.md, "The order strategy", "Parameters from the image"):
//   - the order rises from order_min to order_max as the mean squared intensity error e falls:
//       order = round(order_min + (order_max - order_min) t),  e0 the first frame's error,
//       t = 1 / (1 + (e / eps) (e - eps) / (e0 - eps))   (order_schedule: rational), or
//       t = exp(-10 e / (e0 - e)), e at most e0          (order_schedule: exponential);
//     when e stalls (|de / d2e| < stall_ratio over the last three frames) order_max grows by
//     order_growth, up to order_cap;
//   - Krawtchouk's p and Hahn's alpha, beta are placed from the centroid and the spread of the
//     current and the taught image at every frame.
// polarity: inverted takes the moments and places the parameters on 1 - I / 255, the public
// implementation's gray, instead of I / 255 (docs/direct_laws.md, "Polarity"); the error, the
// stop rules and m00 stay on I. preset: a named set of the order, gain and schedule keys
// (docs/direct_laws.md, "Presets"); keys given beside it override its values.
#include <algorithm>
#include <climits>
#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "control/dense_step.h"
#include "control/law_checks.h"
#include "control/servo_law.h"
#include "control/twist_solver.h"
#include "core/error.h"
#include "features/orthogonal_moments.h"
#include "schema/fields.h"

namespace pmvs {
namespace {

enum class DomPolarity { kDirect, kInverted };
enum class DomSchedule { kRational, kExponential };
enum class DomPreset { kPmvs, k2022_11, k2023_05, kHead };

const std::vector<std::pair<std::string, DomPolarity>>& PolarityNames() {
  static const std::vector<std::pair<std::string, DomPolarity>> n = {
      {"direct", DomPolarity::kDirect}, {"inverted", DomPolarity::kInverted}};
  return n;
}
const std::vector<std::pair<std::string, DomSchedule>>& ScheduleNames() {
  static const std::vector<std::pair<std::string, DomSchedule>> n = {
      {"rational", DomSchedule::kRational}, {"exponential", DomSchedule::kExponential}};
  return n;
}
const std::vector<std::pair<std::string, DomPreset>>& PresetNames() {
  static const std::vector<std::pair<std::string, DomPreset>> n = {
      {"pmvs", DomPreset::kPmvs},  // then the public implementation's, the newest first
      {"head", DomPreset::kHead},
      {"2023_05", DomPreset::k2023_05},
      {"2022_11", DomPreset::k2022_11}};
  return n;
}

// servo.dom (docs/direct_laws.md, "Reference tunings"). The defaults are the public
// implementation's: its polarity and the preset 2022_11.
struct DomParams {
  DomPreset preset = DomPreset::k2022_11;
  DomPolarity polarity = DomPolarity::kInverted;
  DomFamily family = DomFamily::kHahn;
  int order_min = 4;
  int order_max = 8;
  int order_cap = 24;           // the most that stalls can raise order_max to
  double order_epsilon = 5e-4;  // eps: the mean squared error (on [0, 1]) of the top order
  double stall_ratio = 0.1;
  double order_growth = 1.2;
  DomSchedule order_schedule = DomSchedule::kExponential;
  int border_px = 10;
  double gain = 0.5;           // the law's lambda (the paper's)
  double tolerance = 2e-5;     // converged when the RMS intensity error (on [0, 1]) is below
};

// The presets (docs/direct_laws.md, "Presets"): pmvs's own set, and three sets of the public
// implementation's history (its parameters file and order schedule at a date).
void ApplyPreset(DomParams& p) {
  struct Set {
    int order_min, order_max, order_cap;
    double order_epsilon, stall_ratio, order_growth, gain;
    DomSchedule schedule;
  };
  Set s{4, 8, 20, 5e-4, 0.1, 1.2, 0.5, DomSchedule::kRational};  // pmvs
  switch (p.preset) {
    case DomPreset::kPmvs:
      break;
    case DomPreset::k2022_11:
      s = {4, 8, 24, 5e-4, 0.1, 1.2, 0.5, DomSchedule::kExponential};
      break;
    case DomPreset::k2023_05:
      s = {6, 16, 24, 1e-3, 0.1, 1.1, 0.03, DomSchedule::kRational};
      break;
    case DomPreset::kHead:  // no stall growth: order_growth 1 keeps order_max
      s = {6, 16, 16, 1e-3, 0.1, 1.0, 0.03, DomSchedule::kRational};
      break;
  }
  p.order_min = s.order_min;
  p.order_max = s.order_max;
  p.order_cap = s.order_cap;
  p.order_epsilon = s.order_epsilon;
  p.stall_ratio = s.stall_ratio;
  p.order_growth = s.order_growth;
  p.gain = s.gain;
  p.order_schedule = s.schedule;
}

void Fields(FieldVisitor& v, DomParams& p) {
  // A reader that changes the preset sets its keys first; the keys read after it override them.
  // Writers and listers leave the preset as it is, so they see the values the keys hold.
  const DomPreset before = p.preset;
  v.Enum("preset", p.preset, PresetNames());
  if (p.preset != before) ApplyPreset(p);
  v.Enum("polarity", p.polarity, PolarityNames());
  v.Enum("family", p.family, DomFamilyNames());
  v.Int("order_min", p.order_min, 1, 40);
  v.Int("order_max", p.order_max, 1, 40);
  v.Int("order_cap", p.order_cap, 1, 40);
  v.Double("order_epsilon", p.order_epsilon, Positive());
  v.Double("stall_ratio", p.stall_ratio, NonNegative());
  v.Double("order_growth", p.order_growth, Range{1, 10, false, false, "must be a number in [1, 10]"});
  v.Enum("order_schedule", p.order_schedule, ScheduleNames());
  v.Int("border_px", p.border_px, kPhotometricMargin, INT_MAX);
  v.Double("gain", p.gain, Positive());
  v.Double("tolerance", p.tolerance, Positive());
  v.Check(p.order_min <= p.order_max, "order_max", "must be >= order_min");
  v.Check(p.order_max <= p.order_cap, "order_cap", "must be >= order_max");
}

// The first rows of a basis: the functions up to `order` (they do not depend on the highest order).
DomBasis Truncated(const DomBasis& b, int order) {
  auto axis = [&](const DomPolynomials& P) {
    return DomPolynomials{P.t.topRows(order + 1), P.a.head(order + 2), P.b.head(order + 1)};
  };
  return DomBasis{b.grid, axis(b.x), axis(b.y)};
}

class DomLaw : public ServoLaw {
 public:
  DomLaw(const ServoShared& c, const DomParams& p)
      : config_(c),
        p_(p),
        mask_(DofMask(c.dof)),
        family_(p_.family),
        interaction_(c.interaction.value_or(Interaction::kMean)) {}

  DepthNeeds DepthNeeded() const override { return DepthNeedsOf(config_.depth, interaction_); }
  // servo.interaction, the mean when unset (docs/direct_laws.md, "Reference tunings").
  std::optional<Interaction> InteractionUsed() const override { return interaction_; }
  // v = -gain pinv(L) e: a proportional law, tau = 1 / gain (docs/stop_rules.md).
  std::optional<double> TimeConstantGain() const override { return p_.gain; }

  void Teach(const GrayImage& desired, const Intrinsics& k, const TaughtDepth& depth) override {
    desired_ = desired;
    if (inverted()) desired_features_ = 255.0f - desired;
    k_ = k;
    plane_ = depth.plane;
    if (depth.map) desired_depth_ = *depth.map;
    grid_ = MakeDomGrid(desired.cols(), desired.rows(), p_.border_px);
    stats_star_ = ComputeDomImageStats(features_star(), grid_);
    m00_star_ = CompareImages(desired, desired, p_.border_px, k).m00;
    order_max_ = p_.order_max;
    mse_.clear();
    if (family_ == DomFamily::kTchebichef) {  // one basis: the taught image's sums once
      fixed_basis_ = MakeDomBasis(family_, grid_, p_.order_cap + 2, {}, {});
      fixed_star_ = ProjectDom(features_star(), k, *fixed_basis_, true);
    }
  }

  ServoCommand Step(const ServoFrame& f) override {
    ServoCommand out;
    out.phase = "dom";
    out.tolerance = p_.tolerance;
    const DenseImageFacts facts = CompareImages(*f.image, desired_, p_.border_px, f.k);
    out.error_norm = facts.rms;
    out.m00 = facts.m00;
    if (!TargetVisible(facts.m00, m00_star_, config_.lost_m00_fraction, out)) return out;
    mse_.push_back(facts.rms * facts.rms);
    const int order = Order();
    // The image the moments are taken of: I, or 255 - I (on [0, 1]: 1 - I / 255).
    GrayImage flipped;
    if (inverted()) flipped = 255.0f - *f.image;
    const GrayImage& image = inverted() ? flipped : *f.image;
    // The basis of this frame, and the taught image's sums in it.
    const Interaction mode = interaction_;
    const bool need_current_L = mode != Interaction::kDesired;
    DomAxisParameters qx, qy;
    DomBasis basis;
    DomProjection star;
    if (fixed_basis_) {
      basis = *fixed_basis_;
      star = fixed_star_;
    } else {
      PlaceDomParameters(family_, ComputeDomImageStats(image, grid_), stats_star_, grid_, qx, qy);
      basis = MakeDomBasis(family_, grid_, order + 2, qx, qy);
      star = ProjectDom(features_star(), k_, basis, mode != Interaction::kCurrent);
    }
    const DomProjection cur =
        ProjectDom(image, f.k, need_current_L ? Truncated(basis, order + 2) : Truncated(basis, order),
                   need_current_L);
    const Eigen::VectorXd e = DomMoments(cur, order) - DomMoments(star, order);
    // Each image's L on its depth (servo_law.h's table): the closed sums on a plane, else L_I
    // with each pixel's depth summed against the basis (features/orthogonal_moments.h,
    // DomInteractionPerPixel).
    auto interaction = [&](const GrayImage& im, const DomProjection& p, const Intrinsics& k,
                           const InverseDepth& zi) {
      return zi.is_plane() ? DomInteraction(p, basis, k, zi.plane(), order)
                           : DomInteractionPerPixel(im, p, k, basis, zi, order);
    };
    Eigen::MatrixXd L;
    if (mode != Interaction::kCurrent) {
      const DepthImage* desired_map = desired_depth_.size() ? &desired_depth_ : nullptr;
      L = interaction(features_star(), star, k_,
                      DesiredImageDepth(config_.depth, plane_, desired_map));
    }
    if (need_current_L) {  // the paper measures depth (RGB-D)
      const Eigen::MatrixXd Lc = interaction(image, cur, f.k, CurrentImageDepth(config_.depth, plane_, f));
      L = mode == Interaction::kCurrent ? Lc : 0.5 * (L + Lc);
    }
    out.s = Logged(order, qx, qy);
    out.s_star = out.s;
    out.e = Eigen::VectorXd::Zero(out.s.size());
    if (!AllFinite(e, L, "moments or interaction matrix", out)) return out;
    const TwistSolution sol = SolveTwist(L, e, mask_, p_.gain);
    if (!AcceptTwist(sol, "moments' interaction matrix", out)) return out;
    Stall();
    return out;
  }

  std::vector<std::string> FeatureNames() const override {
    switch (family_) {
      case DomFamily::kKrawtchouk:
        return {"order", "p_x", "p_y"};
      case DomFamily::kHahn:
        return {"order", "alpha_x", "beta_x", "alpha_y", "beta_y"};
      default:
        return {"order"};
    }
  }

  nlohmann::json Summary() const override {
    return {{"family", FieldVisitor::NameOf(p_.family, DomFamilyNames())}, {"order_max_last", order_max_}, {"order_last", order_last_}};
  }

 private:
  // The order strategy (docs/direct_laws.md, "The order strategy").
  int Order() {
    const double e = mse_.back(), e0 = mse_.front(), eps = p_.order_epsilon;
    double t = 1;
    if (p_.order_schedule == DomSchedule::kExponential) {
      t = e < e0 ? std::exp(-10 * e / (e0 - e)) : 0.0;  // the first frame at order_min
    } else if (e0 > eps) {
      t = 1 / (1 + (e / eps) * (e - eps) / (e0 - eps));
    }
    t = std::clamp(t, 0.0, 1.0);
    order_last_ = static_cast<int>(std::lround(p_.order_min + (order_max_ - p_.order_min) * t));
    return order_last_;
  }

  // After a frame: a stalled error raises the top order (the paper's order_max *= 1.2).
  void Stall() {
    const size_t n = mse_.size();
    if (n < 3) return;
    const double d = mse_[n - 1] - mse_[n - 2], h = mse_[n - 1] - 2 * mse_[n - 2] + mse_[n - 3];
    if (std::abs(d / h) < p_.stall_ratio) {
      order_max_ = std::min(p_.order_cap, static_cast<int>(p_.order_growth * order_max_));
    }
  }

  Eigen::VectorXd Logged(int order, const DomAxisParameters& qx, const DomAxisParameters& qy) const {
    switch (family_) {
      case DomFamily::kKrawtchouk:
        return Eigen::Vector3d(order, qx.p, qy.p);
      case DomFamily::kHahn: {
        Eigen::VectorXd s(5);
        s << order, qx.alpha, qx.beta, qy.alpha, qy.beta;
        return s;
      }
      default:
        return Eigen::VectorXd::Constant(1, order);
    }
  }

  bool inverted() const { return p_.polarity == DomPolarity::kInverted; }
  const GrayImage& features_star() const { return inverted() ? desired_features_ : desired_; }

  ServoShared config_;
  DomParams p_;
  std::array<bool, 6> mask_;
  DomFamily family_;
  Interaction interaction_;
  GrayImage desired_;
  GrayImage desired_features_;  // 255 - desired_ with polarity inverted
  Intrinsics k_;
  Plane plane_;
  DepthImage desired_depth_;  // servo.depth desired or mean
  DomGrid grid_;
  DomImageStats stats_star_;
  double m00_star_ = 0;
  int order_max_ = 0, order_last_ = 0;
  std::vector<double> mse_;
  std::optional<DomBasis> fixed_basis_;
  DomProjection fixed_star_;
};

}  // namespace

std::unique_ptr<LawParams> DomLawParams() { return std::make_unique<LawParamsOf<DomParams>>(); }

std::unique_ptr<ServoLaw> MakeDomLaw(const ServoConfig& config) {
  return std::make_unique<DomLaw>(config, config.law_params.Get<DomParams>());
}

}  // namespace pmvs
