// ViSP 3.5's own closed loop, the reference a pmvs verdict is checked against (docs/stop_rules.md,
// "The ViSP reference"): vpImageSimulator renders the texture on its plane, vpMomentObject /
// vpMomentCommon / vpFeatureMomentCommon give the moment features (xn, yn, an, sx, sy, alpha; alpha
// made unique over 2 pi by ViSP's reference third-order moments), vpServo applies
// v = -lambda L*^+ (s - s*) with L at the desired pose, and vpSimulatorCamera integrates v over
// each sampling period with the exponential map. The set-up is pmvs's scenario convention: the
// target at (R(dR) R*, t* + dT) in the initial camera frame, R* = Rz(rz*), t* = (0, 0, Z*).
#pragma once
#include <string>
#include <vector>

#include <Eigen/Core>

namespace pmvs::reference {

struct VispLoopOptions {
  std::string texture;  // a PNG, read as gray by ViSP
  double target_width_m = 0.4;
  int width = 320, height = 240;
  double fovy_deg = 45;  // px = py = (H / 2) / tan(fovy / 2), principal point ((W-1)/2, (H-1)/2)
  double zstar_m = 0.8, rz_star_deg = 10;
  double lambda = 0.5;
  double rate_hz = 25;  // vpSimulatorCamera's sampling period is 1 / rate_hz
  int max_iterations = 1500;
  double stop_error = 1e-5;  // stop once |s - s*| is below this (ViSP's images have no AA)
};

struct VispLoopResult {
  int iterations = 0;            // frames run
  int iterations_to_1e3 = -1;    // first frame with |s - s*| < 1e-3 (-1: never)
  double final_error = 0;        // |s - s*| at the last frame
  double final_translation_mm = 0, final_rotation_deg = 0;  // camera vs desired camera
  bool target_lost = false;      // the image went black (m00 = 0)
  std::vector<double> error_norm;  // per frame
};

VispLoopResult RunVispMomentServo(const VispLoopOptions& options, const Eigen::Vector3d& dT_m,
                                  const Eigen::Vector3d& dR_deg);

}  // namespace pmvs::reference
