// The plant's world (docs/architecture.md, "The plant"): the target, the simulated time, the
// reset between runs, and the scenario's perturbations applied to what the plant simulates.
#pragma once
#include <memory>

#include <Eigen/Geometry>

#include "perturb/perturbation_engine.h"
#include "scenario/scenario.h"

namespace pmvs {

class PlantWorld {
 public:
  virtual ~PlantWorld() = default;

  // world_T_target, the CV target frame (scenarios/README.md: x along the texture's columns, y
  // down its rows, z into the target).
  virtual const Eigen::Isometry3d& world_T_target() const = 0;
  // The distance (metres, positive on the textured side) of the optical centre from the target's
  // surface, given the camera's pose camera_T_target: the stop rule plane_crossed reads it. The
  // plane's by default; a plant with target.shape the surface's (robot/target_surface.h); in a
  // world, the nearest geometry in the camera's view (robot/world_scene.h, NearestInView), from
  // the plant's own camera pose.
  virtual double SurfaceDistance(const Eigen::Isometry3d& camera_T_target) const {
    // The CV target frame has z into the target, so the camera sits at negative z.
    return -camera_T_target.inverse().translation().z();
  }
  // Simulated time, seconds.
  virtual double time() const = 0;
  // Back to the state construction left, for the next run in the same world
  // (ServoSession::Reset): simulated time 0, at rest, every edit of the world undone (the MuJoCo
  // plant: the model as built, mj_resetData and mj_forward, textures re-uploaded where a
  // perturbation changed them; the GL context is kept).
  virtual void Reset() = 0;

  // The scenario's perturbations on this plant: the engine, and its world-side hooks applied to
  // what this plant simulates (lights, materials, occluders need the MuJoCo world, which the
  // MuJoCo plant hands over as a PerturbedWorld; the ray-cast plant hands over none, and the
  // engine refuses those keys with an InputError naming the key).
  virtual std::unique_ptr<PerturbationEngine> MakePerturbations(const Scenario& s) = 0;
  virtual void ApplyTeachPerturbations(PerturbationEngine& e) = 0;
  virtual void ApplyWorldPerturbations(PerturbationEngine& e) = 0;
};

}  // namespace pmvs
