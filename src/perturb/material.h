// Scenario key perturbations.material (material.cc).
#pragma once
#include <optional>

namespace pmvs {

// Target material, MuJoCo's units (each in [0, 1]); unset = the model's value.
struct MaterialPerturbation {
  std::optional<double> specular;
  std::optional<double> shininess;
  std::optional<double> reflectance;
};

}  // namespace pmvs
