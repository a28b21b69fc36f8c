// perturbations.depth_sensor (perturb/depth_sensor.cc): the noise's sigma grows as Z^2, the range
// limits leave no return (0), quantisation rounds to its step, latency delays by whole frames, a
// seed repeats the maps bit for bit; and a law with servo.depth: current sees the perturbed depth
// (its run differs from the clean one) and still arrives, on the ray-cast plant.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "loop/servo_run.h"
#include "perturb/perturbation_engine.h"
#include "scenario/scenario.h"

namespace pmvs {
namespace {

std::unique_ptr<PerturbationEngine> Engine(const std::string& depth_sensor) {
  const Scenario s = LoadDefaultScenario({"perturbations.depth_sensor=" + depth_sensor});
  return MakePerturbationEngine(s.perturbations, PerturbationContextOf(s), nullptr);
}

double NoiseSigma(PerturbationEngine& e, double Z) {
  DepthImage d = DepthImage::Constant(200, 200, static_cast<float>(Z));
  e.ProcessDepth(&d, 0);
  const Eigen::ArrayXXd r = d.cast<double>() - Z;
  return std::sqrt(r.square().mean());
}

TEST(DepthSensor, NoiseGrowsAsZSquared) {
  auto e = Engine("{noise_z2: 0.002, seed: 5}");
  const double near = NoiseSigma(*e, 0.5), far = NoiseSigma(*e, 1.0);
  std::printf("[depth sensor] sigma at 0.5 m %.3f mm, at 1 m %.3f mm (0.002 Z^2: 0.5 and 2 mm)\n",
              1e3 * near, 1e3 * far);
  EXPECT_NEAR(near, 0.002 * 0.25, 0.03 * 0.002 * 0.25);
  EXPECT_NEAR(far, 0.002, 0.03 * 0.002);
  auto a = Engine("{noise_z2: 0.002, seed: 9}"), b = Engine("{noise_z2: 0.002, seed: 9}");
  DepthImage x = DepthImage::Constant(50, 50, 0.8f), y = x;
  a->ProcessDepth(&x, 0);
  b->ProcessDepth(&y, 0);
  EXPECT_EQ((x - y).abs().maxCoeff(), 0.0f);
}

TEST(DepthSensor, RangeQuantisationAndLatency) {
  auto e = Engine("{quantize_mm: 5, min_range_m: 0.3, max_range_m: 2, latency_frames: 1}");
  DepthImage d(1, 5);
  d << 0.0f, 0.2f, 0.8123f, 1.9991f, 2.5f;
  DepthImage first = d;
  e->ProcessDepth(&first, 0);
  EXPECT_EQ(first(0, 0), 0.0f);  // no return stays none
  EXPECT_EQ(first(0, 1), 0.0f);  // nearer than min_range_m
  EXPECT_NEAR(first(0, 2), 0.810f, 1e-6);
  EXPECT_NEAR(first(0, 3), 2.0f, 1e-6);
  EXPECT_EQ(first(0, 4), 0.0f);  // beyond max_range_m
  DepthImage second = DepthImage::Constant(1, 5, 1.0f);
  e->ProcessDepth(&second, 1);
  EXPECT_EQ((second - first).abs().maxCoeff(), 0.0f);  // one frame late
}

TEST(DepthSensor, ALawWithTheFramesDepthSeesTheNoiseAndArrives) {
  std::vector<std::string> sets = {"robot.model=raycast", "camera.width=160", "camera.height=120",
                                   "servo.law=pgm", "servo.interaction=mean",
                                   "servo.depth=current"};
  RunOptions o;
  o.write_files = false;
  o.progress = false;
  o.keep_log = true;
  const RunResult clean = RunServo(LoadDefaultScenario(sets), o);
  sets.push_back("perturbations.depth_sensor={noise_z2: 0.003, quantize_mm: 1, seed: 2}");
  const RunResult noisy = RunServo(LoadDefaultScenario(sets), o);
  std::printf("[depth sensor] pgm, L the mean, servo.depth current: clean %s after %d frames, %.4f mm; "
              "noisy depth %s after %d frames, %.4f mm\n",
              clean.summary["status"].get<std::string>().c_str(), clean.iterations,
              clean.summary["final_pose_error"]["translation_norm_mm"].get<double>(),
              noisy.summary["status"].get<std::string>().c_str(), noisy.iterations,
              noisy.summary["final_pose_error"]["translation_norm_mm"].get<double>());
  EXPECT_TRUE(clean.success);
  EXPECT_TRUE(noisy.success);
  EXPECT_NE(clean.summary["final_pose_error"]["translation_norm_mm"].get<double>(),
            noisy.summary["final_pose_error"]["translation_norm_mm"].get<double>());
}

}  // namespace
}  // namespace pmvs
