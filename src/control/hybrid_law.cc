// The paper's recommendation (section IV-B): photometric moments first, for their large
// convergence domain, then pure luminance near convergence, for its accuracy. The switch happens
// once, when |s - s*| of the moments falls below servo.hybrid.switch_feature_error, or the RMS
// image error (on [0, 1]) below servo.hybrid.switch_image_error when that is set (> 0). The
// moment features are logged throughout; phase and switch iteration go to log.csv and summary.json.
// Each phase is its registered law with its own block: servo.moments (its gain too) and
// servo.luminance.
#include "control/servo_law.h"
#include "schema/fields.h"

namespace pmvs {

namespace {

// A part of the hybrid law: the registered law of that name, with the same configuration.
std::unique_ptr<ServoLaw> Part(const ServoConfig& c, const char* law) {
  ServoConfig part = c;
  part.law = law;
  return MakeServoLaw(part);
}

// servo.hybrid (the luminance phase reads servo.luminance, the luminance law's block).
struct HybridParams {
  double switch_feature_error = 1e-3;  // switch when |s - s*| falls below this
  double switch_image_error = 0.0;     // ... or the RMS image error below this (0 = unused)
};

void Fields(FieldVisitor& v, HybridParams& h) {
  v.Double("switch_feature_error", h.switch_feature_error, NonNegative());
  v.Double("switch_image_error", h.switch_image_error, NonNegative());
}

class HybridLaw : public ServoLaw {
 public:
  explicit HybridLaw(const ServoConfig& c)
      : p_(c.law_params.Get<HybridParams>()),
        moments_(Part(c, "moments")),
        luminance_(Part(c, "luminance")) {
    if (p_.switch_image_error > 0) probe_ = Part(c, "luminance");
  }

  void Teach(const GrayImage& desired, const Intrinsics& k, const TaughtDepth& depth) override {
    moments_->Teach(desired, k, depth);
    luminance_->Teach(desired, k, depth);
    if (probe_) probe_->Teach(desired, k, depth);
  }
  DepthNeeds DepthNeeded() const override {
    const DepthNeeds a = moments_->DepthNeeded(), b = luminance_->DepthNeeded();
    return {a.at_teach || b.at_teach, a.per_frame || b.per_frame};
  }

  // The moments phase's L; the luminance phase logs the moment features but steps on the image.
  Eigen::MatrixXd InteractionMatrix() const override {
    return switch_iteration_ < 0 ? moments_->InteractionMatrix() : Eigen::MatrixXd();
  }

  ServoCommand Step(const ServoFrame& f) override {
    ServoCommand m = moments_->Step(f);
    if (switch_iteration_ < 0 && m.status == LawStatus::kOk) {
      const bool by_features = m.error_norm < p_.switch_feature_error;
      bool by_image = false;
      // The RMS image error comes from a second luminance law that only measures: stepping the
      // controlling one would use up its Levenberg-Marquardt mu schedule during the moments
      // phase, so that it would start with mu_final instead of mu_initial.
      if (probe_) by_image = probe_->Step(f).error_norm < p_.switch_image_error;
      if (by_features || by_image) switch_iteration_ = f.iteration;
    }
    if (switch_iteration_ < 0) return m;
    ServoCommand l = luminance_->Step(f);
    // Keep the moment features in the log, so both phases plot on one axis.
    l.s = m.s;
    l.s_star = m.s_star;
    l.e = m.e;
    l.diagnostics = m.diagnostics;
    // |e| becomes the luminance law's RMS image error at the switch: not comparable with the
    // moments' |s - s*| before it (ServoCommand::error_jump).
    l.error_jump = f.iteration == switch_iteration_;
    return l;
  }

  std::vector<std::string> FeatureNames() const override { return moments_->FeatureNames(); }
  std::vector<std::string> DiagnosticNames() const override {
    return moments_->DiagnosticNames();
  }

  nlohmann::json Summary() const override {
    nlohmann::json j = moments_->Summary();
    j.update({{"switch_iteration", switch_iteration_},
              {"switched", switch_iteration_ >= 0},
              {"switch_feature_error", p_.switch_feature_error},
              {"switch_image_error", p_.switch_image_error}});
    return j;
  }

  std::vector<std::string> Warnings() const override { return moments_->Warnings(); }
  // The moment phase's: its windows and its interaction matrix.
  std::optional<double> TimeConstantGain() const override { return moments_->TimeConstantGain(); }
  std::optional<Interaction> InteractionUsed() const override {
    return moments_->InteractionUsed();
  }

 private:
  HybridParams p_;
  std::unique_ptr<ServoLaw> moments_, luminance_, probe_;
  int switch_iteration_ = -1;
};

}  // namespace

std::unique_ptr<LawParams> HybridLawParams() {
  return std::make_unique<LawParamsOf<HybridParams>>();
}

std::unique_ptr<ServoLaw> MakeHybridLaw(const ServoConfig& config) {
  return std::make_unique<HybridLaw>(config);
}

}  // namespace pmvs
