// Scenario keys perturbations.lighting and perturbations.teach_lighting (lighting_schedule.cc).
#pragma once
#include <Eigen/Core>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace pmvs {

// A light change. Gains multiply the light's colour in the model; a scalar gain applies to R, G
// and B alike. step: the values hold from start_s to end_s (or forever); ramp: they go linearly
// from the model's values at start_s to these at end_s; sine: gain(t) = g (1 + amplitude
// sin(2 pi frequency_hz (t - start_s))) between start_s and end_s. teach_lighting's events have no
// times: they apply to the desired image.
enum class LightingKind { kStep, kRamp, kSine };
const std::vector<std::pair<std::string, LightingKind>>& LightingKindNames();

struct LightingEvent {
  std::string light = "all";  // a light's name in the model, "all", "headlight" or "ambient"
  double start_s = 0.0;
  std::optional<double> end_s;
  LightingKind kind = LightingKind::kStep;
  std::optional<Eigen::Vector3d> diffuse;
  std::optional<Eigen::Vector3d> ambient;
  std::optional<Eigen::Vector3d> specular;
  std::optional<Eigen::Vector3d> position;   // world frame, metres
  std::optional<Eigen::Vector3d> direction;  // world frame; the lighting normalises it
  double frequency_hz = 0.0;
  double amplitude = 0.0;
};

}  // namespace pmvs
