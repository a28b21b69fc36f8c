// The MuJoCo world that the world-side mechanisms act on (perturbation.h, docs/robustness.md):
// the model and data they edit (lights, material, occluder bodies, the target's texture,
// actuator ranges), and how an edited texture reaches the renderer's GL context. Included by the
// world-side mechanisms' files and by the plant that simulates a MuJoCo world
// (plant/mujoco_plant.h); the loop sees it only as perturbation.h's forward declaration.
#pragma once
#include <mujoco/mujoco.h>

#include <functional>

namespace pmvs {

// Re-uploads a texture a mechanism changed in mjModel to the GL context (Renderer::UploadTexture).
using TextureUpload = std::function<void(int texid)>;

struct PerturbedWorld {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  // Unset (no renderer, e.g. the behaviour fingerprint's world), texture edits are not shown.
  TextureUpload upload;
};

}  // namespace pmvs
