// Scenario key perturbations.depth_sensor (depth_sensor.cc): what an RGB-D camera's depth map
// suffers, applied to each rendered depth map before a law sees it: each frame's (servo.depth:
// current or mean) and the desired view's at teach (desired or mean), the latter without the
// latency (docs/domain.md, "Depth").
#pragma once
#include <cstdint>

namespace pmvs {

struct DepthSensorPerturbation {
  double noise_z2 = 0.0;     // Gaussian noise of sigma = noise_z2 Z^2 (per metre), structured light
  double quantize_mm = 0.0;  // Z rounded to multiples of this many millimetres; 0 = off
  double min_range_m = 0.0;  // no return nearer than this; 0 = none
  double max_range_m = 0.0;  // no return beyond this; 0 = none
  int latency_frames = 0;    // the law sees the depth this many frames late
  // No return at a depth edge: a pixel whose depth differs from one of its 4 neighbours' by more
  // than this many metres (both sides of the edge), as structured light and stereo lose them; 0 =
  // off.
  double edge_jump_m = 0.0;
  // Misregistration of the depth map against the intensity image: the map a law sees at pixel
  // (u, v) is the true one at the pixel that (u, v) comes from by a rotation of rotation_deg about
  // the image centre, then a shift of (shift_px[0], shift_px[1]) pixels (nearest pixel; no return
  // where that falls outside the image).
  double shift_px[2] = {0.0, 0.0};
  double rotation_deg = 0.0;
  // No return at grazing incidence: a pixel whose surface (its normal from the back-projected
  // neighbours) meets the viewing ray more than grazing_deg away from head-on; 90 = off.
  double grazing_deg = 90.0;
  std::uint64_t seed = 1;
};

}  // namespace pmvs
