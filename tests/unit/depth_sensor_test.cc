// perturbations.depth_sensor (perturb/depth_sensor.cc): the noise's sigma grows as Z^2, the range
// limits leave no return (0), quantisation rounds to its step, latency delays by whole frames, a
// seed repeats the maps bit for bit; depth edges lose their returns and the misregistration moves
// the map; grazing incidence loses its return where the closed form says; and a law with servo.depth: current sees the perturbed depth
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

// The desired view's depth at teach: the same faults but no latency, and noise from a stream of
// its own, so each frame's depth is the same whether or not a view was taught.
TEST(DepthSensor, TheTaughtDepthHasTheFaultsButNeitherTheLatencyNorTheFramesNoise) {
  const std::string sensor = "{noise_z2: 0.002, quantize_mm: 5, max_range_m: 2, latency_frames: 2, seed: 4}";
  auto e = Engine(sensor);
  DepthImage t(1, 3);
  t << 0.8123f, 1.9f, 2.5f;
  e->ProcessTaughtDepth(&t);  // at once, not 2 frames late
  EXPECT_EQ(t(0, 2), 0.0f);   // beyond max_range_m
  for (int i = 0; i < 2; ++i) {
    EXPECT_GT(t(0, i), 0.0f);
    EXPECT_NEAR(t(0, i) / 0.005, std::round(t(0, i) / 0.005), 1e-3) << i;  // on the 5 mm steps
  }
  auto taught = Engine(sensor), fresh = Engine(sensor);
  DepthImage view = DepthImage::Constant(40, 40, 0.8f);
  taught->ProcessTaughtDepth(&view);
  for (int frame = 0; frame < 4; ++frame) {
    DepthImage a = DepthImage::Constant(40, 40, 0.8f + 0.01f * frame), b = a;
    taught->ProcessDepth(&a, frame);
    fresh->ProcessDepth(&b, frame);
    EXPECT_EQ((a - b).abs().maxCoeff(), 0.0f) << frame;
  }
  // Its noise is not the first frame's.
  DepthImage first = DepthImage::Constant(40, 40, 0.8f);
  Engine(sensor)->ProcessDepth(&first, 0);
  EXPECT_GT((view - first).abs().maxCoeff(), 0.0f);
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

// Both sides of a depth edge lose their return, and so does a pixel next to one without a return;
// the misregistration moves the map by its shift and its rotation about the image centre.
TEST(DepthSensor, EdgesAndMisregistration) {
  DepthImage d(3, 6);
  d << 0.8f, 0.8f, 0.8f, 1.0f, 1.0f, 1.0f,  //
      0.8f, 0.8f, 0.8f, 1.0f, 1.0f, 1.0f,   //
      0.8f, 0.8f, 0.81f, 1.0f, 1.0f, 0.0f;
  auto e = Engine("{edge_jump_m: 0.05}");
  DepthImage edges = d;
  e->ProcessDepth(&edges, 0);
  DepthImage want(3, 6);
  want << 0.8f, 0.8f, 0.0f, 0.0f, 1.0f, 1.0f,  //
      0.8f, 0.8f, 0.0f, 0.0f, 1.0f, 0.0f,      //
      0.8f, 0.8f, 0.0f, 0.0f, 0.0f, 0.0f;
  EXPECT_EQ((edges - want).abs().maxCoeff(), 0.0f) << edges;

  DepthImage ramp(4, 5);
  for (int v = 0; v < 4; ++v)
    for (int u = 0; u < 5; ++u) ramp(v, u) = 1.0f + 0.1f * u + 0.01f * v;
  auto shift = Engine("{shift_px: [2, 1]}");
  DepthImage shifted = ramp;
  shift->ProcessDepth(&shifted, 0);
  for (int v = 0; v < 4; ++v)
    for (int u = 0; u < 5; ++u) {
      const float expect = u >= 2 && v >= 1 ? ramp(v - 1, u - 2) : 0.0f;
      EXPECT_EQ(shifted(v, u), expect) << u << " " << v;
    }
  auto turn = Engine("{rotation_deg: 180}");
  DepthImage turned = ramp;
  turn->ProcessDepth(&turned, 0);
  for (int v = 0; v < 4; ++v)
    for (int u = 0; u < 5; ++u) EXPECT_EQ(turned(v, u), ramp(3 - v, 4 - u)) << u << " " << v;
}

// grazing_deg against the closed form: on the plane 1/Z = (A, B, C) . (x, y, 1), whose normal is
// (A, B, C), the ray through (x, y) meets it at cos theta = |(A, B, C) . (x, y, 1)| /
// (|(A, B, C)| |(x, y, 1)|). A plane turned 55 degrees about the camera's y axis spans 33 to 77
// degrees of incidence across a 45-degree view: with grazing_deg 60, every pixel beyond 60.5
// degrees loses its return and every pixel below 59.5 keeps it.
TEST(DepthSensor, GrazingAnglesLoseTheirReturn) {
  const Scenario s = LoadDefaultScenario(
      {"camera.width=160", "camera.height=120", "perturbations.depth_sensor={grazing_deg: 60}"});
  auto e = MakePerturbationEngine(s.perturbations, PerturbationContextOf(s), nullptr);
  const Intrinsics k = PinholeFromFovy(160, 120, s.camera.fovy_deg);
  const double a = 55 * M_PI / 180, d = 0.8;
  const Eigen::Vector3d abc = Eigen::Vector3d(std::sin(a), 0, std::cos(a)) / d;
  DepthImage depth(120, 160);
  for (int v = 0; v < 120; ++v)
    for (int u = 0; u < 160; ++u)
      depth(v, u) = static_cast<float>(1 / abc.dot(Eigen::Vector3d(k.x(u), k.y(v), 1)));
  DepthImage seen = depth;
  e->ProcessDepth(&seen, 0);
  int dropped = 0, kept = 0, wrong = 0;
  for (int v = 0; v < 120; ++v)
    for (int u = 0; u < 160; ++u) {
      const Eigen::Vector3d r(k.x(u), k.y(v), 1);
      const double theta = std::acos(std::abs(abc.dot(r)) / (abc.norm() * r.norm())) * 180 / M_PI;
      if (theta > 60.5) wrong += seen(v, u) != 0, ++dropped;
      if (theta < 59.5) wrong += seen(v, u) != depth(v, u), ++kept;
    }
  std::printf("[depth sensor] grazing 60 deg: %d pixels beyond 60.5 deg, %d below 59.5, %d wrong\n",
              dropped, kept, wrong);
  EXPECT_GT(dropped, 2000);
  EXPECT_GT(kept, 2000);
  EXPECT_EQ(wrong, 0);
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
