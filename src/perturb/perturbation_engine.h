// The scheduled perturbations of a run (docs/robustness.md; scenario key `perturbations`,
// documented in scenarios/README.md). The run loop calls these hooks and nothing else; the engine
// holds one mechanism per line of perturbation_list.inc (perturbation.h), so every mechanism
// lives under src/perturb/, one file each:
//   world side (what the camera really sees): lighting, material, occluders, static occlusion;
//   sensor side (what the image becomes): noise, quantisation, blur, vignetting, latency;
//   controller side (what the law believes): calibration errors.
// No MuJoCo here: the world-side hooks take the plant's PerturbedWorld (perturbed_world.h).
#pragma once
#include <memory>

#include "core/image.h"
#include "core/intrinsics.h"
#include "core/pose.h"
#include "perturb/perturbation.h"
#include "perturb/perturbations.h"

namespace pmvs {

class PerturbationEngine {
 public:
  virtual ~PerturbationEngine() = default;
  // Before the desired image is rendered: the teach lighting (and no occlusion). w is the world
  // the engine was made with (null without one: then no world-side mechanism was built).
  virtual void ApplyTeach(PerturbedWorld* w) = 0;
  // Before each frame of the run is rendered, at simulated time t: lights, occluders, texture.
  virtual void ApplyWorld(PerturbedWorld* w, double t) = 0;
  // The rendered gray image (0..255) becomes what the sensor delivers at this frame (noise, blur,
  // vignetting, quantisation, latency). Deterministic for a given seed.
  virtual GrayImage ProcessImage(const GrayImage& rendered, int iteration) = 0;
  // The rendered depth (metres, 0 for no return) becomes what the depth sensor delivers at this
  // frame (perturbations.depth_sensor: range, noise, quantisation, latency), in place.
  virtual void ProcessDepth(DepthImage* depth, int iteration) = 0;
  // The desired view's depth at teach, as the same sensor delivers it (no latency; a random
  // stream of its own, so that each frame's depth is unchanged by it), in place.
  virtual void ProcessTaughtDepth(DepthImage* depth) = 0;
  // The intrinsics the controller uses (calibration errors), from the true ones.
  virtual Intrinsics ControllerIntrinsics(const Intrinsics& truth) const = 0;
  // The Z* the controller uses (calibration error on Z*).
  virtual double ControllerZstar(double truth) const = 0;
  // A hand-eye rotation error: the law's twist is expressed in the frame the controller believes
  // is the camera's; this returns it in the true camera frame.
  virtual Vector6d ControllerTwistToCamera(const Vector6d& v_believed) const = 0;
  // perturbations.robot.control_rate_hz: the twist that reaches the joints at this frame, updated
  // every CommandHoldFrames frames and held in between (the law still runs every frame).
  virtual Vector6d HoldCommand(const Vector6d& v_camera, int iteration) = 0;
};

// Frames per command update: max(1, round(camera.rate_hz / perturbations.robot.control_rate_hz)),
// 1 when control_rate_hz is unset.
int CommandHoldFrames(const Perturbations& p, double rate_hz);

// Builds the engine for a scenario's perturbations on world w (null: no MuJoCo world, and every
// world-side key refused, RequireWorld). Throws InputError naming the key when a perturbation
// refers to something the model does not have (e.g. an unknown light). Applies the model-side
// settings at once: target material, occluder geoms, joint_velocity_saturation (caps every
// actuator's ctrlrange), so call it once the world is built (plant/mujoco_plant.h,
// CreateServoWorld).
std::unique_ptr<PerturbationEngine> MakePerturbationEngine(const Perturbations& p,
                                                           const PerturbationContext& ctx,
                                                           PerturbedWorld* w);

}  // namespace pmvs
