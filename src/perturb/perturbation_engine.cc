// The engine: composes the mechanisms of perturb_internal.h behind PerturbationEngine.
#include "perturb/perturbation_engine.h"

#include <algorithm>
#include <cmath>

#include "perturb/perturb_internal.h"

namespace pmvs {

int CommandHoldFrames(const Scenario& s) {
  const auto& r = s.perturbations.robot.control_rate_hz;
  if (!r) return 1;
  return std::max(1, static_cast<int>(std::lround(s.camera.rate_hz / *r)));
}

namespace {

class Engine : public PerturbationEngine {
 public:
  Engine(const Scenario& s, mjModel* m)
      : p_(s.perturbations),
        lights_(s.perturbations, m),
        occluders_(s.perturbations.occluders, m),
        painter_(s.perturbations.static_occlusion, m),
        sensor_(s.perturbations.sensor),
        hand_eye_(HandEyeRotation(s.perturbations.calibration)),
        hold_frames_(CommandHoldFrames(s)) {
    if (p_.material) ApplyMaterial(*p_.material, m);
    if (const auto& sat = p_.robot.joint_velocity_saturation) {
      for (int a = 0; a < m->nu; ++a) {
        m->actuator_ctrlrange[2 * a] = std::max(m->actuator_ctrlrange[2 * a], -*sat);
        m->actuator_ctrlrange[2 * a + 1] = std::min(m->actuator_ctrlrange[2 * a + 1], *sat);
      }
    }
  }

  void ApplyTeach(mjModel* m, mjData* d) override {
    lights_.ApplyTeach(m, d);
    occluders_.Hide(m, d);
    Upload(painter_.Set(m, false));
  }

  void ApplyWorld(mjModel* m, mjData* d, double t) override {
    lights_.Apply(m, d, t);
    occluders_.Apply(m, d, t);
    Upload(painter_.Set(m, true));
  }

  GrayImage ProcessImage(const GrayImage& rendered, int) override {
    return sensor_.Process(rendered);
  }

  Intrinsics ControllerIntrinsics(const Intrinsics& truth) const override {
    return PerturbIntrinsics(p_.calibration, truth);
  }

  double ControllerZstar(double truth) const override {
    return truth * p_.calibration.zstar_scale;
  }

  Vector6d ControllerTwistToCamera(const Vector6d& v) const override {
    Vector6d out;
    out.head<3>() = hand_eye_ * v.head<3>();
    out.tail<3>() = hand_eye_ * v.tail<3>();
    return out;
  }

  Vector6d HoldCommand(const Vector6d& v, int iteration) override {
    if (iteration % hold_frames_ == 0 || !held_valid_) {
      held_ = v;
      held_valid_ = true;
    }
    return held_;
  }

 private:
  void Upload(int texid) {
    if (texid >= 0 && upload_) upload_(texid);
  }

  Perturbations p_;
  LightingSchedule lights_;
  OccluderSet occluders_;
  TexturePainter painter_;
  SensorModel sensor_;
  Eigen::Matrix3d hand_eye_;
  int hold_frames_ = 1;
  Vector6d held_ = Vector6d::Zero();
  bool held_valid_ = false;
};

}  // namespace

std::unique_ptr<PerturbationEngine> MakePerturbationEngine(const Scenario& s, mjModel* m) {
  return std::make_unique<Engine>(s, m);
}

}  // namespace pmvs
