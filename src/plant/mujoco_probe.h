// The MuJoCo plant's parts without a renderer or GL, for the behaviour fingerprint
// (loop/fingerprint.h, docs/results.md "Results that cannot go stale"): a robot model as a
// carrier, and what the world-side perturbations write into the MuJoCo world. The loop sees them
// through this header, which includes no MuJoCo header.
#pragma once
#include <cstdint>
#include <memory>
#include <vector>

#include "plant/carrier.h"
#include "scenario/scenario.h"

namespace pmvs {

// robot.model's MuJoCo robot model in the scenario's scene (scene, texture, target, physics
// timestep as the MuJoCo plant loads them; the camera's fovy and MSAA, which do not move the
// robot, as the scene has them), without a renderer. Throws InputError or SetupError.
std::unique_ptr<PlantCarrier> MakeMujocoCarrier(const Scenario& s);

// What the world-side perturbations have written into the MuJoCo world at one moment.
struct WorldPerturbationState {
  // Per light and coordinate i < 3 * nlight: the model's diffuse, ambient, specular and the
  // data's light_xdir, light_xpos (five values per i); then every mocap body's position
  // (occluders), then every material's specular and shininess.
  std::vector<double> values;
  // The model's texture bytes folded as texture = texture * 31 + byte (static occlusion).
  std::uint64_t texture = 0;
};

// The scenario's perturbations on its MuJoCo scene (robot.model's robot, no renderer): the state
// after the teach hook, then after the world hook at each time of `times` (seconds, in order),
// each followed by mj_forward. Throws InputError as the MuJoCo plant's perturbations do.
std::vector<WorldPerturbationState> TraceWorldPerturbations(const Scenario& s,
                                                            const std::vector<double>& times);

// A world (docs/3d_scenes.md, "Any MJCF world") as the MuJoCo plant composes it, without a
// renderer: the resolved scenario's Z* and target frame (plant/world_resolve.h), every geom's
// type, size, position and material, every mesh vertex and texture coordinate, the textures'
// bytes (folded as in WorldPerturbationState), the clip planes, the overview camera's position, and
// the nearest geometry in view (the stop rule) from the desired camera and from the initial one.
std::vector<double> ProbeWorld(const Scenario& s);

}  // namespace pmvs
