// Calibration errors: what the controller believes (intrinsics, Z*, hand-eye rotation), not the
// simulated world.
#include <Eigen/Geometry>
#include <cmath>

#include "perturb/perturbation.h"
#include "perturb/perturbations.h"
#include "schema/fields.h"

namespace pmvs {
namespace {

// true_camera_R_believed_camera = Rx Ry Rz (hand_eye_rotation_deg).
Eigen::Matrix3d HandEyeRotation(const CalibrationPerturbation& c) {
  const Eigen::Vector3d a = c.hand_eye_rotation_deg * M_PI / 180.0;
  return (Eigen::AngleAxisd(a(0), Eigen::Vector3d::UnitX()) *
          Eigen::AngleAxisd(a(1), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(a(2), Eigen::Vector3d::UnitZ()))
      .toRotationMatrix();
}

class Calibration : public Perturbation {
 public:
  explicit Calibration(const CalibrationPerturbation& c) : c_(c), hand_eye_(HandEyeRotation(c)) {}

  void ControllerIntrinsics(Intrinsics* k) const override {
    k->fx *= c_.fx_scale;
    k->fy *= c_.fy_scale;
    k->cx += c_.cx_offset_px;
    k->cy += c_.cy_offset_px;
  }
  void ControllerZstar(double* zstar) const override { *zstar *= c_.zstar_scale; }
  // The law's twist is expressed in the frame the controller believes is the camera's.
  void ControllerTwistToCamera(Vector6d* v) const override {
    Vector6d out;
    out.head<3>() = hand_eye_ * v->head<3>();
    out.tail<3>() = hand_eye_ * v->tail<3>();
    *v = out;
  }

 private:
  CalibrationPerturbation c_;
  Eigen::Matrix3d hand_eye_;
};

}  // namespace

void CalibrationFields(FieldVisitor& v, const std::string& name, CalibrationPerturbation& c) {
  v.Map(name, [&](FieldVisitor& m) {
    m.Double("fx_scale", c.fx_scale, Positive());
    m.Double("fy_scale", c.fy_scale, Positive());
    m.Double("cx_offset_px", c.cx_offset_px, AnyFinite());
    m.Double("cy_offset_px", c.cy_offset_px, AnyFinite());
    m.Double("zstar_scale", c.zstar_scale, Positive());
    m.Vector("hand_eye_rotation_deg", c.hand_eye_rotation_deg, AnyFinite());
  });
}

std::unique_ptr<Perturbation> MakeCalibration(const Perturbations& p, const PerturbationContext&,
                                              PerturbedWorld*) {
  return std::make_unique<Calibration>(p.calibration);
}

}  // namespace pmvs
