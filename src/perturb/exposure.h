// Scenario key perturbations.exposure (exposure.cc).
#pragma once

namespace pmvs {

// The camera's gain and black offset during the run, against those of the desired image: each
// run image becomes gain I + offset (gray levels), before the sensor's noise, blur and
// quantisation. Auto-exposure that adapts between teach and run, or a lifted black level.
struct ExposurePerturbation {
  double gain = 1.0;
  double offset = 0.0;
};

}  // namespace pmvs
