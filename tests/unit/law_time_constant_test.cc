// Each law's time constant, which its stop windows count (docs/stop_rules.md, "Each law's time
// constant"), through the real servo loop on the ray-cast plant:
//   - the proportional laws (moments, weighted moments, dom) count 1 / their own gain;
//   - the Levenberg-Marquardt laws (luminance, pgm) count their servo.<law>.time_constant_s;
//   - the derivation of the Levenberg-Marquardt step's slowest mode near the goal,
//     lambda nu / (nu + mu) (control/dense_step.h, SlowestStepRate), predicts the rate at which a
//     luminance run's pose error shrinks, read from the true pose in log.csv.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <Eigen/Eigenvalues>
#include <memory>
#include <ostream>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "control/dense_step.h"
#include "core/intrinsics.h"
#include "features/luminance.h"
#include "plant/servo_plant.h"
#include "scenario/scenario_poses.h"
#include "core/pose.h"
#include "run_support.h"
#include "test_support.h"

namespace pmvs {
namespace {

// The paper's scene at 320 x 240 from a small displacement (2.2 mm and 0.37 deg off the goal).
Scenario Raycast(const std::vector<std::string>& more) {
  std::vector<std::string> sets = {"robot.model=raycast", "camera.width=320", "camera.height=240",
                                   "initial.translation_m=[0.002,-0.001,0.003]",
                                   "initial.rotation_deg=[0.2,0.1,0.3]"};
  sets.insert(sets.end(), more.begin(), more.end());
  return LoadDefaultScenario(sets);
}

struct WindowCase {
  const char* name;
  std::vector<std::string> sets;
  double tau_s;  // the law's own: 1 / gain, or time_constant_s
};

void PrintTo(const WindowCase& c, std::ostream* os) { *os << c.name; }

class LawTimeConstant : public ::testing::TestWithParam<WindowCase> {};

TEST_P(LawTimeConstant, StopWindowsCountIt) {
  std::vector<std::string> sets = GetParam().sets;
  sets.push_back("servo.max_iterations=2");
  const test::RunOutcome o = test::RunQuiet(Raycast(sets), std::string("tau_") + GetParam().name);
  const nlohmann::json w =
      nlohmann::json::parse(test::Slurp(o.dir + "/summary.json"))["stop_windows"];
  EXPECT_NEAR(w["tau_s"].get<double>(), GetParam().tau_s, 1e-9 * GetParam().tau_s);
  // The no-progress window is stop.no_progress_tau (5) time constants, at 30 Hz.
  EXPECT_EQ(w["no_progress_frames"].get<int>(), static_cast<int>(std::lround(150 * GetParam().tau_s)));
}

INSTANTIATE_TEST_SUITE_P(
    Laws, LawTimeConstant,
    ::testing::Values(
        WindowCase{"moments", {"servo.law=moments"}, 2.0},
        WindowCase{"moments_gain_1", {"servo.law=moments", "servo.moments.gain=1"}, 1.0},
        WindowCase{"weighted_gain_0_25", {"servo.law=weighted_moments", "servo.weighted.gain=0.25"}, 4.0},
        WindowCase{"dom", {"servo.law=dom"}, 2.0},
        WindowCase{"dom_2023_05", {"servo.law=dom", "servo.dom.preset=2023_05"}, 1 / 0.03},
        WindowCase{"dom_gain_0_25", {"servo.law=dom", "servo.dom.gain=0.25"}, 4.0},
        WindowCase{"luminance", {"servo.law=luminance"}, 2.0},
        WindowCase{"luminance_3s", {"servo.law=luminance", "servo.luminance.time_constant_s=3"}, 3.0},
        WindowCase{"luminance_gain_unused", {"servo.law=luminance", "servo.luminance.gain=10"}, 2.0},
        WindowCase{"pgm", {"servo.law=pgm"}, 2.0},
        WindowCase{"pgm_1s", {"servo.law=pgm", "servo.pgm.time_constant_s=1"}, 1.0}),
    [](const auto& info) { return std::string(info.param.name); });

// The luminance law's step near the goal. With e = J dp, one frame moves the pose error by
// -lambda dt (H + mu D)^-1 L^T J dp, L the law's interaction matrix (eq. 13 at the desired image),
// J the true one: the change of the rendered image with the pose, by central differences of
// ray-cast renders. Its slowest eigenvalue predicts the rate at which a run's translation error
// shrinks once the faster modes are gone (frames 20 to 80, still at mu_initial = 0.01). With
// J = L that is lambda nu / (nu + mu) (SlowestStepRate); both are far below lambda = 30 1/s, and
// mu_final (1e-4) makes the mode fast: the run converges within a few frames of the switch.
TEST(LevenbergMarquardtStep, SlowestModePredictsTheRunsRate) {
  const Scenario sc = Raycast({"servo.law=luminance", "output.frame_every=0"});
  const test::RunOutcome o = test::RunQuiet(sc, "tau_luminance_rate");
  ASSERT_EQ(o.status, "converged");
  const int border = 10;
  const double lambda = 30, mu = 0.01, dt = 1.0 / 30;

  std::unique_ptr<ServoPlant> plant = MakeServoPlant(sc);
  PlantCamera& camera = *plant;
  PlantCarrier& carrier = *plant;
  const Eigen::Isometry3d w_T_des = DesiredCameraWorldPose(sc);
  carrier.PlaceCamera(w_T_des);
  const GrayImage desired = camera.RenderGray();
  const Eigen::MatrixXd L = ComputeLuminance(desired, camera.intrinsics(),
                                             Plane{0, 0, 1 / sc.desired.depth_m}, border).L;
  Eigen::MatrixXd J(L.rows(), 6);
  const double h[6] = {2e-4, 2e-4, 2e-4, 2e-4, 2e-4, 2e-4};  // m, rad
  for (int i = 0; i < 6; ++i) {
    Vector6d d = Vector6d::Zero();
    d(i) = h[i];
    carrier.PlaceCamera(w_T_des * ExpTwist(d, 1));
    const Eigen::VectorXd plus = LuminanceValues(camera.RenderGray(), border);
    carrier.PlaceCamera(w_T_des * ExpTwist(-d, 1));
    const Eigen::VectorXd minus = LuminanceValues(camera.RenderGray(), border);
    J.col(i) = (plus - minus) / (2 * h[i]);
  }
  const Eigen::MatrixXd H = L.transpose() * L;
  const Eigen::MatrixXd A = H + mu * Eigen::MatrixXd(H.diagonal().asDiagonal());
  const Eigen::VectorXcd g = Eigen::EigenSolver<Eigen::MatrixXd>(A.ldlt().solve(L.transpose() * J))
                                 .eigenvalues();
  std::vector<double> rates;  // lambda g, ascending
  for (int i = 0; i < g.size(); ++i) rates.push_back(lambda * g(i).real());
  std::sort(rates.begin(), rates.end());
  const double model = SlowestStepRate(H, mu, lambda), fast = SlowestStepRate(H, 1e-4, lambda);

  const test::PoseTrace trace = test::ReadPoseTrace(o.dir);
  ASSERT_GT(trace.t_mm.size(), 85u);
  const double measured = std::log(trace.t_mm[20] / trace.t_mm[80]) / (60 * dt);
  std::printf("[lm] slow modes at mu 0.01: %.3f and %.3f 1/s with the rendered J (the next %.1f), "
              "%.3f 1/s with J = L; %.3f 1/s measured; at mu 1e-4 (J = L): %.2f 1/s; %d frames\n",
              rates[0], rates[1], rates[2], model, measured, fast, o.iterations);
  // The run's rate lies between the slowest mode's and 5 % above the second's, both far below
  // lambda = 30 1/s, which the four other modes are near.
  EXPECT_GT(measured, 0.95 * rates[0]);
  EXPECT_LT(measured, 1.05 * rates[1]);
  EXPECT_LT(rates[1], 3.0);
  EXPECT_GT(rates[2], 20.0);
  // The model's own slowest rate (J = L) is of the same order: within a factor of 2.
  EXPECT_GT(model, 0.5 * measured);
  EXPECT_LT(model, 2 * measured);
  EXPECT_GT(fast, 10 * model);
  EXPECT_LT(o.iterations, 90 + 10);
}

TEST(LevenbergMarquardtStep, SlowestRateOfADiagonalHessianIsTheGainOverOnePlusMu) {
  // H diagonal: D^-1/2 H D^-1/2 = I, every mode at lambda / (1 + mu); Gauss-Newton (mu = 0): lambda.
  const Eigen::MatrixXd H = Eigen::Vector3d(4, 9, 0.25).asDiagonal();
  EXPECT_NEAR(SlowestStepRate(H, 0.01, 30), 30 / 1.01, 1e-12);
  EXPECT_NEAR(SlowestStepRate(H, 0, 30), 30, 1e-12);
  // Two nearly collinear columns: nu = 1 - cos(angle) is small, so is the slowest rate.
  Eigen::MatrixXd J(3, 2);
  J << 1, 1, 0, 0.01, 0, 0;
  const Eigen::MatrixXd H2 = J.transpose() * J;
  const double c = 1 / std::sqrt(1 + 1e-4);  // cos of the angle between the columns
  const double nu = 1 - c;
  EXPECT_NEAR(SlowestStepRate(H2, 0.01, 30), 30 * nu / (nu + 0.01), 1e-9);
}

}  // namespace
}  // namespace pmvs
