// Scenario key perturbations.sensor (sensor_model.cc).
#pragma once
#include <cstdint>

namespace pmvs {

struct SensorPerturbation {
  double noise_sigma = 0.0;    // additive Gaussian noise, gray levels (0..255 scale)
  bool quantize = false;       // round to 8 bits after noise
  double blur_sigma_px = 0.0;  // Gaussian blur
  double vignetting = 0.0;     // fractional darkening at the image corners, 0..1
  int latency_frames = 0;      // the law sees the image this many frames late
  std::uint64_t seed = 1;
};

}  // namespace pmvs
