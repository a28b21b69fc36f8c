// Photometric (pure luminance) servoing, Collewet & Marchand (2011): s = I over the image minus a
// border, L_I of eq. (13) at the desired pose, and the Levenberg-Marquardt-like law
//   v = -lambda (H + mu diag(H))^-1 L^T (I - I*),  H = L^T L,
// with mu scheduled from mu_initial to mu_final at switch_iteration (the defaults are ViSP's
// photometricVisualServoing example's: lambda 30, mu 0.01 then 1e-4 after 90 iterations), or the
// Gauss-Newton variant (mu = 0). Intensities stay in gray levels 0..255 as in ViSP; the reported
// error norm is the RMS intensity error on the [0, 1] scale.
#include <climits>
#include <cmath>
#include <optional>

#include "control/dense_step.h"
#include "control/law_checks.h"
#include "control/servo_law.h"
#include "control/twist_solver.h"
#include "core/error.h"
#include "features/luminance.h"
#include "schema/fields.h"

namespace pmvs {
namespace {

enum class LuminanceMethod { kLevenbergMarquardt, kGaussNewton };

const std::vector<std::pair<std::string, LuminanceMethod>>& LuminanceMethodNames() {
  static const std::vector<std::pair<std::string, LuminanceMethod>> names = {
      {"levenberg_marquardt", LuminanceMethod::kLevenbergMarquardt},
      {"gauss_newton", LuminanceMethod::kGaussNewton}};
  return names;
}

// servo.luminance: also the hybrid law's luminance phase.
struct LuminanceParams {
  int border_px = 10;  // pixels ignored along the image border (the gradients need neighbours)
  double mu_initial = 0.01;
  double mu_final = 1e-4;
  double tolerance = 2e-5;     // converged when the RMS intensity error (on [0, 1]) is below this
  int switch_iteration = 90;   // iteration at which mu goes from mu_initial to mu_final
  double gain = 30;            // lambda of the luminance law (ViSP's photometric example's)
  // The time constant its stop windows count (s): its step is dead-beat near the goal, so it is
  // no 1/gain (docs/stop_rules.md, "Each law's time constant").
  double time_constant_s = 2.0;
  LuminanceMethod method = LuminanceMethod::kLevenbergMarquardt;
};

void Fields(FieldVisitor& v, LuminanceParams& c) {
  v.Int("border_px", c.border_px, 0, INT_MAX);
  v.Double("mu_initial", c.mu_initial, NonNegative());
  v.Double("mu_final", c.mu_final, NonNegative());
  v.Int("switch_iteration", c.switch_iteration, 0, INT_MAX);
  v.Double("tolerance", c.tolerance, Positive());
  v.Double("gain", c.gain, Positive());
  v.Double("time_constant_s", c.time_constant_s, Positive());
  v.Enum("method", c.method, LuminanceMethodNames());
}

class LuminanceLaw : public ServoLaw {
 public:
  LuminanceLaw(const ServoShared& c, const LuminanceParams& p);
  void Teach(const GrayImage& desired, const Intrinsics& k, const TaughtDepth& depth) override;
  ServoCommand Step(const ServoFrame& f) override;
  std::vector<std::string> FeatureNames() const override { return {}; }
  // L is the desired image's alone, whatever servo.interaction says.
  DepthNeeds DepthNeeded() const override {
    return DepthNeedsOf(config_.depth, Interaction::kDesired);
  }
  std::optional<Interaction> InteractionUsed() const override { return Interaction::kDesired; }
  std::optional<double> TimeConstantGain() const override { return 1.0 / p_.time_constant_s; }

 private:
  // L at the desired image with the depth of servo.depth (servo_law.h, DesiredImageDepth).
  void DesiredJacobian();

  ServoShared config_;
  LuminanceParams p_;
  std::array<bool, 6> mask_;
  Eigen::VectorXd s_star_;
  Eigen::MatrixXd L_, H_;  // L at the desired pose (controlled columns), H = L^T L
  int iterations_ = 0;
  GrayImage desired_;
  Intrinsics k_;
  Plane plane_;
  DepthImage desired_depth_;  // servo.depth desired or mean
};

LuminanceLaw::LuminanceLaw(const ServoShared& c, const LuminanceParams& p)
    : config_(c), p_(p), mask_(DofMask(c.dof)) {}

void LuminanceLaw::Teach(const GrayImage& desired, const Intrinsics& k, const TaughtDepth& depth) {
  desired_ = desired;
  k_ = k;
  plane_ = depth.plane;
  if (depth.map) desired_depth_ = *depth.map;
  s_star_ = LuminanceValues(desired, p_.border_px);
  DesiredJacobian();
}

void LuminanceLaw::DesiredJacobian() {
  const InverseDepth zi = DesiredImageDepth(config_.depth, plane_,
                                            desired_depth_.size() ? &desired_depth_ : nullptr);
  const LuminanceFeature lf = ComputeLuminance(desired_, k_, zi, p_.border_px);
  L_ = MaskedColumns(lf.L, mask_);
  H_ = L_.transpose() * L_;
}

ServoCommand LuminanceLaw::Step(const ServoFrame& f) {
  ServoCommand out;
  out.phase = "luminance";
  out.tolerance = p_.tolerance;
  const Eigen::VectorXd s = LuminanceValues(*f.image, p_.border_px);
  if (s.size() != s_star_.size()) throw MathError("luminance: image size changed since teach");
  const Eigen::VectorXd e = s - s_star_;
  out.error_norm = std::sqrt(e.squaredNorm() / e.size()) / 255.0;
  out.m00 = s.sum();
  if (!AllFinite(e, Eigen::MatrixXd(), "intensities", out)) return out;
  const bool lm = p_.method == LuminanceMethod::kLevenbergMarquardt;
  const double mu = !lm ? 0.0 : (iterations_ < p_.switch_iteration ? p_.mu_initial : p_.mu_final);
  ++iterations_;
  const DenseStep step = SolveDenseStep(H_, L_.transpose() * e, mu, p_.gain);
  if (!AcceptDenseStep(step, "luminance Hessian", out)) return out;
  out.v = UnmaskTwist(step.x, mask_);
  return out;
}

}  // namespace

std::unique_ptr<LawParams> LuminanceLawParams() {
  return std::make_unique<LawParamsOf<LuminanceParams>>();
}

std::unique_ptr<ServoLaw> MakeLuminanceLaw(const ServoConfig& config) {
  return std::make_unique<LuminanceLaw>(config, config.law_params.Get<LuminanceParams>());
}

}  // namespace pmvs
