// A behaviour fingerprint (docs/results.md, "Results that cannot go stale"): short deterministic
// runs without GL, one per part whose behaviour the committed results depend on, each reduced to
// a 64-bit hash of what it produced. A results file records the fingerprint of the code that made
// it (its provenance.json); a test fails when the code's fingerprint has moved since, so results
// are regenerated, or the change is shown not to alter them, before they can go stale.
//   law:NAME         every registered law through RunServo on the ray-cast plant with its
//                    reference renderer (160x120, 150 frames from a far pose): log.csv and the
//                    verdict
//   sensor           the moments law with every sensor, exposure, calibration and command-rate
//                    perturbation on, on the same plant
//   robot:NAME       every MuJoCo robot model moved by a fixed twist sequence, without rendering:
//                    camera poses, joints and twist tracking
//   robot:raycast    the ray-cast plant with its fast renderer (core/plane_raster.h): its images
//                    and poses under a fixed twist sequence
//   scene:worlds     the shipped torus world as composed and resolved, without rendering: Z*,
//                    the target frame, geoms, meshes, textures, the stop rule's probe
//   depth_sensor     perturbations.depth_sensor on a fixed depth map over three frames
//   world            the world-side perturbations written into the MuJoCo model over 3 s
//   scene:shapes     every target shape's mesh, surface points and offsets (robot/target_surface.h),
//                    without rendering: what the non-planar scenes' results depend on
// Numbers are hashed at 9 significant digits, so that the last bits of a libm call cannot move it;
// `pmvs fingerprint` runs it with the scalar kernels (the moment kernels of every SIMD set are
// bit-identical, core/simd_dispatch.h, but the dense laws' AVX2 filters round differently).
#pragma once
#include <map>
#include <string>

#include <nlohmann/json.hpp>

namespace pmvs {

// {"version", "entries": {name: 16 hex digits}}. Writes only under a temporary folder of $TMPDIR,
// removed before it returns. Throws SetupError when MuJoCo's scene cannot be loaded.
nlohmann::json BehaviourFingerprint();

}  // namespace pmvs
