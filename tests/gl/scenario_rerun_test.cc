// The resolved scenario a run writes into summary.json reproduces the run: saved to a file (JSON is
// YAML) and run again, it gives a byte-identical log.csv. The scenario sets many keys away from
// their defaults, perturbations included, so a key the dump drops or alters shows up as a
// different run.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "test_support.h"

namespace pmvs {
namespace {

// A short run: hybrid law (moments, then luminance), 160x120, every kind of perturbation.
const char* kScenario = R"(
name: rerun
camera: {width: 160, height: 120, fovy_deg: 50, rate_hz: 25}
desired: {depth_m: 0.7, rotation_deg: 5}
initial: {translation_m: [0.02, -0.01, 0.05], rotation_deg: [2, -1, 4]}
servo:
  law: hybrid
  gain: 0.8
  features: [xn, yn, an, sx, sy, alpha]
  adaptive_gain: {enabled: true, at_zero: 1.2, at_infinity: 0.3, slope_at_zero: 2}
  max_iterations: 40
  hybrid: {switch_feature_error: 0.45}
  luminance: {border_px: 6, mu_initial: 0.02, switch_iteration: 20, gain: 2}
  border: {margin_px: 1}
  moments: {black_level: 3}
physics: {timestep: 0.004}
robot: {joint_velocity_limit: 0.8, damping: 0.002}
perturbations:
  lighting:
    - {light: key, start_s: 0.2, direction: [-0.64, -0.4, -2]}  # not normalised
    - {light: fill, kind: sine, frequency_hz: 2, amplitude: 0.1, diffuse: 1}
  teach_lighting:
    - {light: fill, diffuse: 0.9}
  material: {specular: 0.2}
  occluders:
    - {shape: sphere, size: [0.02, 0.02, 0.02], path: [{t_s: 0, position_m: [-0.3, 0, 0.4]}, {t_s: 1.6, position_m: [0.3, 0, 0.4]}]}
  static_occlusion: {rect_uv: [0.1, 0.1, 0.2, 0.3], gray: 40}
  sensor: {noise_sigma: 1.5, blur_sigma_px: 0.7, vignetting: 0.1, latency_frames: 1, seed: 11}
  calibration: {fx_scale: 1.02, cx_offset_px: 1.5, zstar_scale: 1.05, hand_eye_rotation_deg: [0.5, 0, 0.5]}
  robot: {joint_velocity_saturation: 0.3, control_rate_hz: 12.5}
output: {frame_every: 0}
)";

// Runs `pmvs run file --out dir`; returns the exit code (0 converged, 1 another status).
int RunScenario(const std::string& file, const std::string& dir) {
  return test::RunPmvs({"run", file, "--out", dir, "--quiet", "--no-frames"}, {}, dir + ".txt",
                       dir + ".txt");
}

TEST(ScenarioRerun, SummaryScenarioReproducesTheLog) {
  const std::string dir = test::ScratchDir("scenario_rerun");
  std::ofstream(dir + "/first.yaml") << kScenario;
  const int rc = RunScenario(dir + "/first.yaml", dir + "/first");
  ASSERT_TRUE(rc == 0 || rc == 1) << test::Slurp(dir + "/first.txt");
  const nlohmann::json summary = nlohmann::json::parse(test::Slurp(dir + "/first/summary.json"));
  ASSERT_EQ(summary["iterations"], 40) << summary["status"] << summary["message"];
  EXPECT_TRUE(summary["law_details"]["switched"]) << "the luminance phase did not run";

  std::ofstream(dir + "/again.yaml") << summary["scenario"].dump(2);
  ASSERT_EQ(RunScenario(dir + "/again.yaml", dir + "/again"), rc)
      << test::Slurp(dir + "/again.txt");
  const std::string first = test::Slurp(dir + "/first/log.csv");
  const std::string again = test::Slurp(dir + "/again/log.csv");
  EXPECT_GT(first.size(), 1000u);
  EXPECT_TRUE(first == again) << "log.csv differs after rerunning summary.json's scenario";
  const nlohmann::json second = nlohmann::json::parse(test::Slurp(dir + "/again/summary.json"));
  EXPECT_EQ(second["scenario"], summary["scenario"]);
}

}  // namespace
}  // namespace pmvs
