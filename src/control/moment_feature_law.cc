#include "control/moment_feature_law.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "control/law_checks.h"
#include "control/twist_solver.h"
#include "core/dark_background.h"
#include "core/error.h"
#include "features/dense_moment_jets.h"
#include "schema/fields.h"

namespace pmvs {

double TargetPercentile90(const GrayImage& I) {
  std::vector<float> v;
  v.reserve(I.size());
  const float* p = I.data();
  for (Eigen::Index i = 0; i < I.size(); ++i) {
    if (p[i] > 8.0f) v.push_back(p[i]);
  }
  if (v.empty()) return 0;
  auto nth = v.begin() + static_cast<std::ptrdiff_t>(0.9 * (v.size() - 1));
  std::nth_element(v.begin(), nth, v.end());
  return *nth;
}

namespace {

// A branch change of full-turn alpha moves e_alpha by pi (modulo 2 pi), and |e_alpha| by
// |pi - 2 |e_alpha||. Motion moves alpha by a few hundredths of a radian per frame, and its
// error's wrap at +-pi leaves |e_alpha| unchanged. So a frame is an error jump when e_alpha moved
// by more than pi/2 (modulo 2 pi) and |e_alpha| by more than pi/4: near |e_alpha| = pi/2 a
// branch change leaves |e| where it was, and errors on its two sides stay comparable.
constexpr double kAlphaStep = M_PI / 2, kAlphaJump = M_PI / 4;

}  // namespace

const std::vector<std::pair<std::string, AlphaMode>>& AlphaModeNames() {
  static const std::vector<std::pair<std::string, AlphaMode>> names = {
      {"full_turn", AlphaMode::kFullTurn},
      {"full_turn_visp", AlphaMode::kFullTurnVisp},
      {"half_turn", AlphaMode::kHalfTurn}};
  return names;
}

void Fields(FieldVisitor& v, MomentParams& p) {
  v.Enum("alpha", p.alpha, AlphaModeNames());
  v.Bool("intensity_compensation", p.intensity_compensation);
  v.Double("black_level", p.black_level,
           Range{0, 255, false, true, "must be a number of gray levels in [0, 255)"});
  v.Double("gain", p.gain, Positive());
}

MomentFeatureLaw::MomentFeatureLaw(const ServoShared& c, const MomentParams& p, double gain)
    : config_(c),
      p_(p),
      mask_(DofMask(c.dof)),
      gain_(gain),
      interaction_(c.interaction.value_or(Interaction::kDesired)) {
  for (const std::string& f : c.features) FindFeature(f);  // unknown names fail early
  const auto alpha = std::find(c.features.begin(), c.features.end(), "alpha");
  if (alpha != c.features.end()) alpha_index_ = static_cast<int>(alpha - c.features.begin());
  alpha_effective_ = FieldVisitor::NameOf(p_.alpha, AlphaModeNames());
}

std::optional<double> MomentFeatureLaw::TimeConstantGain() const {
  return config_.adaptive_gain.enabled ? config_.adaptive_gain.at_infinity : gain_;
}

std::vector<std::string> MomentFeatureLaw::DiagnosticNames() const {
  if (!alpha_reference_ || alpha_index_ < 0) return {};
  return {"alpha_other_branch", "alpha_threshold", "alpha_turned_mu30", "alpha_turned_mu21",
          "alpha_turned_mu12", "alpha_turned_mu03"};
}

nlohmann::json MomentFeatureLaw::Summary() const {
  nlohmann::json j;
  j["alpha"] = {{"mode", FieldVisitor::NameOf(p_.alpha, AlphaModeNames())},
                {"effective", alpha_effective_}};
  if (alpha_reference_) {
    const std::array<double, 4> r = alpha_reference_->Judged();
    j["alpha"]["reference_mu3"] = std::vector<double>(r.begin(), r.end());
  }
  return j;
}

void MomentFeatureLaw::Teach(const GrayImage& taught, const Intrinsics& k,
                             const TaughtDepth& depth) {
  const Plane& plane = depth.plane;
  zstar_ = 1 / plane.C;  // the desired plane is parallel: C = 1/Z*
  if (p_.intensity_compensation) p90_star_ = TargetPercentile90(taught);
  const GrayImage desired =
      p_.black_level > 0 ? MaskDarkBackground(taught, p_.black_level) : taught;
  Configure(desired, k);
  const Moments m = ImageMoments(desired, k);
  if (!(m(0, 0) > 0)) throw MathError("the desired image has no intensity (m00 = 0)");
  area_star_ = m(0, 0);
  visible_star_ = VisibleArea(desired, k, m);
  alpha_reference_.reset();
  const std::string mode = FieldVisitor::NameOf(p_.alpha, AlphaModeNames());
  alpha_effective_ = mode;
  warnings_.clear();
  if (p_.alpha != AlphaMode::kHalfTurn) {
    const AlphaReference ref = MakeAlphaReference(
        Jets(m, plane, zstar_, area_star_),
        p_.alpha == AlphaMode::kFullTurnVisp ? AlphaThreshold::kVisp : AlphaThreshold::kScaled);
    // A reference without a sign cannot pick a branch: alpha stays half turn for this run, its
    // error wrapped modulo pi (docs/alpha_full_turn.md, "A reference without a sign").
    if (ref.CanPickBranch()) {
      alpha_reference_ = ref;
    } else if (alpha_index_ >= 0) {
      alpha_effective_ = "half_turn";
      warnings_.push_back("servo.moments.alpha: " + mode +
                          ": the taught image's third-order moments are all below the sign "
                          "threshold, so alpha cannot tell a half turn (a centrally symmetric "
                          "target; with full_turn_visp's absolute threshold also a small or dim "
                          "one); this run uses half_turn (errors modulo pi)");
    }
  }
  desired_ = desired;
  k_ = k;
  m_star_ = m;
  plane_ = plane;
  desired_depth_ = depth.map ? *depth.map : DepthImage();
  // The dense form where the desired view's depth map is used (servo_law.h's table), the closed
  // form on the taught plane otherwise; s* is the same either way.
  if (DepthNeeded().at_teach) {
    DesiredFeatures();
  } else {
    s_star_ = StackFeatures(config_.features, Input(m, plane));
  }
}

FeatureInput MomentFeatureLaw::DenseInput(const Moments& m, const GrayImage& image,
                                          const Intrinsics& k, const InverseDepth& zi) const {
  // As Jets builds its input (features/feature.h, MakeFeatureInput), with the dense jets.
  if (!(m(0, 0) > 0)) {
    throw MathError(DenseWeightK() > 0
                        ? "weighted m00 = " + std::to_string(m(0, 0)) +
                              ": no intensity under the weight (target lost or black image)"
                        : "m00 = " + std::to_string(m(0, 0)) +
                              ": the image has no intensity (target lost or black image)");
  }
  FeatureInput in;
  in.m = DenseMomentJets(m, image, k, zi, MomentOptions().intensity_scale, kFeatureMomentOrder - 1,
                         DenseWeightK());
  in.mu = CentredMomentJets(in.m);
  in.zstar = zstar_;
  in.area_star = area_star_ > 0 ? area_star_ : m(0, 0);
  in.alpha_reference = alpha_reference_;
  return in;
}

void MomentFeatureLaw::DesiredFeatures() {
  const InverseDepth zi =
      DesiredImageDepth(config_.depth, plane_, desired_depth_.size() ? &desired_depth_ : nullptr);
  s_star_ = StackFeatures(config_.features, DenseInput(m_star_, desired_, k_, zi));
}

FeatureInput MomentFeatureLaw::Input(const Moments& m, const Plane& plane) const {
  FeatureInput in = Jets(m, plane, zstar_, area_star_);
  in.alpha_reference = alpha_reference_;
  return in;
}

ServoCommand MomentFeatureLaw::Step(const ServoFrame& f) {
  ServoCommand out;
  out.tolerance = config_.tolerance;
  // Optional global-gain compensation (scale the image so its target brightness matches I*'s),
  // then the black level. In this order the mask sees the gain-corrected image, as it saw I*: the
  // mask does not commute with a gain (its ramp is not linear), so the other order leaves the
  // gain's error in the ramp's pixels (measured: docs/robustness.md, "Beyond the paper: the
  // dark-background mask").
  GrayImage dark, scaled;
  const GrayImage* image = f.image;
  if (p_.intensity_compensation) {
    const double p90 = TargetPercentile90(*image);
    if (p90 > 0 && p90_star_ > 0) {
      scaled = *image * static_cast<float>(p90_star_ / p90);
      image = &scaled;
    }
  }
  if (p_.black_level > 0) {
    dark = MaskDarkBackground(*image, p_.black_level);
    image = &dark;
  }
  const Moments m = ImageMoments(*image, f.k);
  out.m00 = m(0, 0);
  out.s_star = s_star_.s;
  const double visible = VisibleArea(*image, f.k, m);
  if (!TargetVisible(visible, visible_star_, config_.lost_m00_fraction, out)) return out;
  const bool need_current = interaction_ != Interaction::kDesired;
  FeatureInput in;
  if (!DepthNeeded().per_frame) {
    const Plane plane = need_current && f.true_plane ? *f.true_plane : Plane{0, 0, 1 / zstar_};
    in = Input(m, plane);
  } else {
    in = DenseInput(m, *image, f.k, CurrentImageDepth(config_.depth, plane_, f));
  }
  const FeatureVector s = StackFeatures(config_.features, in);
  out.s = s.s;
  out.e = FeatureError(s, s_star_);
  out.error_norm = out.e.norm();
  // Full-turn alpha changed branch and |e| jumped with it (ServoCommand::error_jump).
  if (alpha_index_ >= 0 && alpha_index_ < out.e.size() && in.full_turn()) {
    const double e = out.e(alpha_index_), last = last_alpha_error_;
    out.error_jump = std::isfinite(last) &&
                     std::abs(std::remainder(e - last, 2 * M_PI)) > kAlphaStep &&
                     std::abs(std::abs(e) - std::abs(last)) > kAlphaJump;
    last_alpha_error_ = e;
  }
  if (alpha_reference_ && alpha_index_ >= 0) {
    const AlphaBranchTrace t = TraceAlphaBranch(in);
    out.diagnostics.resize(6);
    out.diagnostics << (t.other_branch ? 1 : 0), t.threshold, t.turned[0], t.turned[1], t.turned[2],
        t.turned[3];
  }
  // L_ is the matrix of this step, kept for InteractionMatrix(); assigned in place, so the frame
  // loop allocates nothing for it after the first frame.
  Eigen::MatrixXd& L = L_;
  if (interaction_ == Interaction::kCurrent) L = s.L;
  else if (interaction_ == Interaction::kMean) L = 0.5 * (s.L + s_star_.L);
  else L = s_star_.L;
  if (!AllFinite(out.e, L, "features or interaction matrix", out)) return out;
  const TwistSolution sol =
      SolveTwist(L, out.e, mask_, ServoGain(config_.adaptive_gain, gain_, out.error_norm));
  if (!AcceptTwist(sol, "interaction matrix", out)) return out;
  out.phase = Phase();
  return out;
}

}  // namespace pmvs
