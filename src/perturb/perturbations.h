// The `perturbations` section of a scenario: one member per line of perturbation_list.inc, each
// described and run by its own files (perturbation.h). scenarios/README.md documents each.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "perturb/calibration.h"
#include "perturb/depth_sensor.h"
#include "perturb/exposure.h"
#include "perturb/lighting_schedule.h"
#include "perturb/material.h"
#include "perturb/occluders.h"
#include "perturb/robot_perturbation.h"
#include "perturb/sensor_model.h"
#include "perturb/static_occlusion.h"

namespace pmvs {

class FieldVisitor;

struct Perturbations {
#define PMVS_PERTURBATION(key, Type, fields, make) Type key;
#include "perturb/perturbation_list.inc"
#undef PMVS_PERTURBATION
};

#define PMVS_PERTURBATION(key, Type, fields, make) \
  void fields(FieldVisitor& v, const std::string& name, Type& value);
#include "perturb/perturbation_list.inc"
#undef PMVS_PERTURBATION

// Every line's keys, in the list's order (perturbations.cc).
void Fields(FieldVisitor& v, Perturbations& p);
// The keys of perturbations, in the list's order.
std::vector<std::string> PerturbationNames();

}  // namespace pmvs
