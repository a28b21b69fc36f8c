// perturbations.exposure (src/perturb/exposure.cc): each run image becomes gain I + offset, before
// the sensor model; and a gain k moves the converged camera along the optical axis to the depth
// sqrt(k) Z* at which the moments' area an = Z* sqrt(a* / a) equals its desired value.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "perturb/perturbation_engine.h"
#include "plant/mujoco_plant.h"
#include "run_support.h"
#include "scenario/scenario.h"
#include "test_support.h"

namespace pmvs {
namespace {

Scenario Baseline(std::vector<std::string> sets) {
  return LoadScenario(test::SourcePath("scenarios/robustness/baseline.yaml"), sets);
}

std::unique_ptr<PerturbationEngine> Engine(const Scenario& s, std::unique_ptr<ServoWorld>* world) {
  *world = CreateServoWorld(s);
  return MakePerturbationEngine(s.perturbations, PerturbationContextOf(s), &(*world)->perturbed);
}

TEST(Exposure, ImageBecomesGainTimesIPlusOffsetBeforeTheSensor) {
  std::unique_ptr<ServoWorld> w;
  auto e = Engine(Baseline({"perturbations.exposure={gain: 1.25, offset: 10}"}), &w);
  GrayImage ramp(40, 60);
  for (int v = 0; v < 40; ++v)
    for (int u = 0; u < 60; ++u) ramp(v, u) = static_cast<float>(u * 3 + v);
  const GrayImage out = e->ProcessImage(ramp, 0);
  EXPECT_EQ((out - (ramp * 1.25f + 10.0f)).abs().maxCoeff(), 0.0f);
  // Before the sensor's quantisation: round(1.5 x 7.6) = 11, not 1.5 x round(7.6) = 12.
  auto q = Engine(
      Baseline({"perturbations.exposure={gain: 1.5}", "perturbations.sensor={quantize: true}"}),
      &w);
  EXPECT_EQ(q->ProcessImage(GrayImage::Constant(2, 2, 7.6f), 0)(0, 0), 11.0f);
  // Unset, the image passes unchanged.
  auto none = Engine(Baseline({}), &w);
  EXPECT_EQ((none->ProcessImage(ramp, 0) - ramp).abs().maxCoeff(), 0.0f);
}

TEST(Exposure, GainKConvergesAtDepthSqrtKZstar) {
  const double zstar = 0.8, k = 0.8;
  const test::RunOutcome ref = test::RunQuiet(Baseline({}), "exposure_ref");
  const test::RunOutcome o =
      test::RunQuiet(Baseline({"perturbations.exposure={gain: 0.8}"}), "exposure_gain");
  // Arrived where the gain puts the goal: converged, or at rest (settled_off_goal: sqrt(k) Z* is
  // 85 mm from the true goal), or out of frames there.
  ASSERT_TRUE(o.status == "converged" || o.status == "settled_off_goal" ||
              o.status == "max_iterations")
      << o.status;
  const double depth = zstar - o.t_mm(2) / 1000.0;  // z < 0 is farther from the target
  std::printf("  exposure gain %.2f: final depth %.4f m, sqrt(k) Z* = %.4f m\n", k, depth,
              std::sqrt(k) * zstar);
  EXPECT_NEAR(depth / (std::sqrt(k) * zstar), 1.0, 1e-3);  // measured 0.7154 m of 0.7155 m
  EXPECT_LT(o.t_mm.head<2>().norm(), ref.t_mm.head<2>().norm() + 2.0);
  EXPECT_LT(o.r_deg.norm(), ref.r_deg.norm() + 0.15);
}

}  // namespace
}  // namespace pmvs
