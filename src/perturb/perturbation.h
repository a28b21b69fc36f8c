// One perturbation's mechanism, built from its line in perturbation_list.inc. The engine
// (perturbation_engine.h) holds one per line and calls each hook of each, in the list's order; a
// hook does nothing unless the mechanism overrides it. No MuJoCo here: the world-side hooks reach
// the MuJoCo world through a PerturbedWorld, defined in perturbed_world.h.
#pragma once
#include <memory>
#include <string>

#include "core/image.h"
#include "core/intrinsics.h"
#include "core/pose.h"

namespace pmvs {

struct Perturbations;  // perturb/perturbations.h
// The MuJoCo world the world-side mechanisms act on (perturb/perturbed_world.h). A plant without
// one (the ray-cast plant, plant/raycast_plant.h) passes null.
struct PerturbedWorld;

// What the mechanisms need to know of the run beyond their own keys.
struct PerturbationContext {
  double rate_hz = 30;      // camera.rate_hz: frames per second
  std::string robot_model;  // robot.model, for the messages
  Intrinsics camera;        // the rendered camera's true intrinsics (the depth sensor's rays)
};

class Perturbation {
 public:
  virtual ~Perturbation() = default;
  // World side: before the desired image is rendered, and before each frame at simulated time t.
  // A mechanism that overrides these was built on a world (RequireWorld), so w is never null here.
  virtual void ApplyTeach(PerturbedWorld* w) {}
  virtual void ApplyWorld(PerturbedWorld* w, double t) {}
  // Sensor side: the rendered gray image (0..255) becomes what the sensor delivers.
  virtual void ProcessImage(GrayImage* image, int iteration) {}
  // The rendered depth (metres, 0 for no return) becomes what the depth sensor delivers.
  virtual void ProcessDepth(DepthImage* depth, int iteration) {}
  // The same for the desired view's depth, taken once at teach: no latency, and its own random
  // stream, so that the frames' depth is the same with or without it.
  virtual void ProcessTaughtDepth(DepthImage* depth) {}
  // Controller side: what the law believes (intrinsics, Z*, the frame of its twist).
  virtual void ControllerIntrinsics(Intrinsics* k) const {}
  virtual void ControllerZstar(double* zstar) const {}
  virtual void ControllerTwistToCamera(Vector6d* v) const {}
  // Robot side: the camera twist that reaches the joints at this frame.
  virtual void HoldCommand(Vector6d* v, int iteration) {}
};

// A world-side mechanism's guard: throws InputError naming perturbations.<key> when there is no
// MuJoCo world to act on (w null: the ray-cast plant).
void RequireWorld(const PerturbedWorld* w, const char* key);

// make(scenario, world) of a list line: the mechanism, or nullptr when it has nothing to do during
// the run (a model-side setting applied at once, or a key another line's mechanism reads). May
// edit the world's model and throw InputError naming the key (an unknown light, too many
// occluders).
using PerturbationFactory = std::unique_ptr<Perturbation> (*)(const Perturbations& p,
                                                              const PerturbationContext& ctx,
                                                              PerturbedWorld* w);

}  // namespace pmvs
