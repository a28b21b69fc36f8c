// Photometric Gaussian mixtures as the feature (Crombez, Mouaddib, Caron, Chaumette, "Visual
// servoing with photometric Gaussian mixtures as dense feature", IEEE T-RO 2019; the feature and
// its interaction matrix: features/gaussian_mixture.h). Two laws, servo.pgm.spread:
//   fixed     e = G(I; lambda) - G(I*; lambda), the step of the dense laws (control/dense_step.h)
//             on L_G at the desired pose;
//   extended  the paper's: the spread is driven too. e = G(I; lambda) - G(I*; lambda*), the
//             unknowns (v, dlambda/dt), the Jacobian [L_G, dG/dlambda]; lambda starts at
//             lambda_g_initial, integrates dlambda/dt from frame to frame and is held in
//             [lambda_g, lambda_g_initial], so that the error can only vanish at the desired pose
//             with lambda = lambda_g. The spreads are given as fractions of the image width.
// The mixture is sampled every floor(lambda / 2) pixels (docs/direct_laws.md, "The sampling
// grid"). With servo.interaction desired (the default) the Jacobian is the taught image's at the
// current spread, recomputed when the spread has moved by servo.pgm.jacobian_refresh of itself;
// current and mean use the current image (and the simulator's plane) at every frame.
// docs/direct_laws.md has the derivation, the reference tuning and where pmvs departs from the
// paper.
#include <algorithm>
#include <climits>
#include <cmath>
#include <optional>

#include "control/dense_step.h"
#include "control/law_checks.h"
#include "control/servo_law.h"
#include "control/twist_solver.h"
#include "core/error.h"
#include "features/gaussian_mixture.h"
#include "schema/fields.h"

namespace pmvs {
namespace {

// servo.pgm (docs/direct_laws.md, "Reference tuning").
enum class PgmSpread { kFixed, kExtended };

const std::vector<std::pair<std::string, PgmSpread>>& PgmSpreadNames() {
  static const std::vector<std::pair<std::string, PgmSpread>> names = {
      {"fixed", PgmSpread::kFixed}, {"extended", PgmSpread::kExtended}};
  return names;
}

struct PgmParams {
  PgmSpread spread = PgmSpread::kExtended;
  // Spreads as fractions of the image width (6.4 and 32 px at 640 x 480), so that a tuning holds
  // at every resolution: the fixed spread, the extended law's final one, and its first one.
  double lambda_g = 0.01;
  double lambda_g_initial = 0.05;
  int border_px = 10;
  // The Levenberg-Marquardt damping, mu_initial then mu_final from switch_iteration on (the
  // luminance law's schedule, ViSP's photometricVisualServoing example).
  double mu_initial = 0.01;
  double mu_final = 1e-4;
  int switch_iteration = 90;
  double gain = 30;  // the law's lambda (ViSP's photometric example's)
  // The time constant its stop windows count (s): its step is dead-beat near the goal, so it is
  // no 1/gain (docs/stop_rules.md, "Each law's time constant").
  double time_constant_s = 2.0;
  // The extended control's gain on the spread (1/s): dlambda/dt = -spread_gain dlambda, where
  // dlambda is the Gauss-Newton step's spread component (docs/direct_laws.md, "The spread's gain").
  double spread_gain = 2.0;
  double tolerance = 2e-5;          // converged when the RMS intensity error (on [0, 1]) is below
  double jacobian_refresh = 0.1;    // desired Jacobian recomputed when lambda moved this fraction
};

void Fields(FieldVisitor& v, PgmParams& p) {
  v.Enum("spread", p.spread, PgmSpreadNames());
  const Range fraction{0, 0.25, true, false, "must be a number in (0, 0.25] (of the image width)"};
  v.Double("lambda_g", p.lambda_g, fraction);
  v.Double("lambda_g_initial", p.lambda_g_initial, fraction);
  v.Int("border_px", p.border_px, kPhotometricMargin, INT_MAX);
  v.Double("mu_initial", p.mu_initial, NonNegative());
  v.Double("mu_final", p.mu_final, NonNegative());
  v.Int("switch_iteration", p.switch_iteration, 0, INT_MAX);
  v.Double("gain", p.gain, Positive());
  v.Double("time_constant_s", p.time_constant_s, Positive());
  v.Double("spread_gain", p.spread_gain, Positive());
  v.Double("tolerance", p.tolerance, Positive());
  v.Double("jacobian_refresh", p.jacobian_refresh, NonNegative());
  v.Check(p.spread != PgmSpread::kExtended || p.lambda_g_initial >= p.lambda_g, "lambda_g_initial",
          "must be >= lambda_g for the extended spread");
}

class PgmLaw : public ServoLaw {
 public:
  PgmLaw(const ServoShared& c, const PgmParams& p)
      : config_(c),
        p_(p),
        mask_(DofMask(c.dof)),
        extended_(p_.spread == PgmSpread::kExtended),
        interaction_(c.interaction.value_or(Interaction::kDesired)) {}

  DepthNeeds DepthNeeded() const override { return DepthNeedsOf(config_.depth, interaction_); }
  // servo.interaction, desired when unset.
  std::optional<Interaction> InteractionUsed() const override { return interaction_; }
  std::optional<double> TimeConstantGain() const override { return 1.0 / p_.time_constant_s; }

  void Teach(const GrayImage& desired, const Intrinsics& k, const TaughtDepth& depth) override {
    desired_ = desired;
    k_ = k;
    plane_ = depth.plane;
    if (depth.map) desired_depth_ = *depth.map;
    lambda_final_ = p_.lambda_g * desired.cols();
    lambda_initial_ = extended_ ? p_.lambda_g_initial * desired.cols() : lambda_final_;
    if (lambda_final_ < 0.5) {
      throw InputError("servo.pgm.lambda_g: " + std::to_string(p_.lambda_g) + " of a " +
                       std::to_string(desired.cols()) + "-pixel image is below half a pixel");
    }
    lambda_ = lambda_initial_;
    rate_ = 0;
    t_prev_.reset();
    fine_ = MakeMixtureGrid(desired.cols(), desired.rows(), p_.border_px,
                            MixtureGridStep(lambda_final_));
    MixtureValues(desired, lambda_final_, fine_, ws_, G_star_fine_);
    m00_star_ = CompareImages(desired, desired, p_.border_px, k).m00;
    jacobian_lambda_ = -1;
    refreshes_ = 0;
    iterations_ = 0;
  }

  ServoCommand Step(const ServoFrame& f) override {
    ServoCommand out;
    out.phase = "pgm";
    out.tolerance = p_.tolerance;
    if (extended_ && t_prev_) {
      lambda_ = std::clamp(lambda_ + rate_ * (f.t - *t_prev_), lambda_final_, lambda_initial_);
    }
    t_prev_ = f.t;
    const DenseImageFacts facts = CompareImages(*f.image, desired_, p_.border_px, f.k);
    out.error_norm = facts.rms;
    out.m00 = facts.m00;
    out.s = Eigen::VectorXd::Constant(1, lambda_);
    out.s_star = Eigen::VectorXd::Constant(1, lambda_final_);
    out.e = out.s - out.s_star;
    if (!TargetVisible(facts.m00, m00_star_, config_.lost_m00_fraction, out)) return out;
    // The grid follows the spread, on the points of the final spread's grid.
    const int m = std::max(1, MixtureGridStep(lambda_) / fine_.step);
    const MixtureGrid grid =
        MakeMixtureGrid(fine_.width, fine_.height, fine_.border, fine_.step * m);
    MixtureValues(*f.image, lambda_, grid, ws_, G_);
    Eigen::VectorXd e(grid.size());
    for (int r = 0; r < grid.rows; ++r)
      for (int c = 0; c < grid.cols; ++c)
        e(r * grid.cols + c) = G_(r * grid.cols + c) - G_star_fine_(r * m * fine_.cols + c * m);
    if (!AllFinite(e, Eigen::MatrixXd(), "mixture", out)) return out;
    UpdateJacobian(f, grid);
    const double mu = iterations_ < p_.switch_iteration ? p_.mu_initial : p_.mu_final;
    ++iterations_;
    const DenseStep step = SolveDenseStep(H_, J_.transpose() * e, mu, p_.gain);
    if (!AcceptDenseStep(step, "mixture Hessian", out)) return out;
    out.v = UnmaskTwist(step.x, mask_);
    rate_ = extended_ ? step.x(step.x.size() - 1) * p_.spread_gain / p_.gain : 0;
    return out;
  }

  std::vector<std::string> FeatureNames() const override { return {"lambda_g_px"}; }

  nlohmann::json Summary() const override {
    return {{"spread", FieldVisitor::NameOf(p_.spread, PgmSpreadNames())},
            {"lambda_g_px", lambda_final_},
            {"lambda_g_initial_px", lambda_initial_},
            {"lambda_g_last_px", lambda_},
            {"jacobian_updates", refreshes_}};
  }

 private:
  // J = [L_G (masked), dG/dlambda when extended] and H = J^T J, at the taught image (desired,
  // recomputed when lambda moved by jacobian_refresh of itself or the grid changed) or at the
  // current one (every frame).
  void UpdateJacobian(const ServoFrame& f, const MixtureGrid& grid) {
    const Interaction mode = interaction_;
    const bool stale = jacobian_lambda_ < 0 || grid.step != jacobian_step_ ||
                       std::abs(lambda_ - jacobian_lambda_) > p_.jacobian_refresh * jacobian_lambda_;
    const DepthImage* desired_map = desired_depth_.size() ? &desired_depth_ : nullptr;
    if (mode != Interaction::kCurrent && stale) {
      desired_jet_ = ComputeMixtureJet(desired_, k_,
                                       DesiredImageDepth(config_.depth, plane_, desired_map),
                                       lambda_, grid, ws_);
      jacobian_lambda_ = lambda_;
      jacobian_step_ = grid.step;
      ++refreshes_;
    }
    if (mode == Interaction::kDesired && !stale) return;
    MixtureJet jet = desired_jet_;
    if (mode != Interaction::kDesired) {
      const MixtureJet cur =
          ComputeMixtureJet(*f.image, f.k, CurrentImageDepth(config_.depth, plane_, f),
                            lambda_, grid, ws_);
      if (mode == Interaction::kCurrent) {
        jet = cur;
      } else {
        jet.L = 0.5 * (jet.L + cur.L);
        jet.dG = 0.5 * (jet.dG + cur.dG);
      }
    }
    J_ = MaskedColumns(jet.L, mask_, extended_ ? 1 : 0);
    if (extended_) J_.col(J_.cols() - 1) = jet.dG;
    H_ = J_.transpose() * J_;
  }

  ServoShared config_;
  PgmParams p_;
  std::array<bool, 6> mask_;
  bool extended_;
  Interaction interaction_;
  GrayImage desired_;
  Intrinsics k_;
  Plane plane_;
  DepthImage desired_depth_;  // servo.depth desired or mean
  MixtureGrid fine_;
  MixtureWorkspace ws_;
  Eigen::VectorXd G_star_fine_, G_;
  double m00_star_ = 0;
  double lambda_ = 0, rate_ = 0;  // the spread now (px), its rate (px/s)
  double lambda_final_ = 0, lambda_initial_ = 0;  // px, from the taught image's width
  std::optional<double> t_prev_;
  MixtureJet desired_jet_;
  double jacobian_lambda_ = -1;
  int jacobian_step_ = 0, refreshes_ = 0, iterations_ = 0;
  Eigen::MatrixXd J_, H_;
};

}  // namespace

std::unique_ptr<LawParams> PgmLawParams() { return std::make_unique<LawParamsOf<PgmParams>>(); }

std::unique_ptr<ServoLaw> MakePgmLaw(const ServoConfig& config) {
  return std::make_unique<PgmLaw>(config, config.law_params.Get<PgmParams>());
}

}  // namespace pmvs
