// The mechanisms behind PerturbationEngine (perturbation_engine.h), one class per file. Internal to
// src/perturb; tests reach them through the engine.
#pragma once
#include <deque>
#include <random>
#include <vector>

#include <mujoco/mujoco.h>

#include "core/image.h"
#include "core/intrinsics.h"
#include "scenario/scenario.h"

namespace pmvs {

// Timed light events (lighting_schedule.cc). Gains multiply the model's original colours (kept at
// construction), so teach and run lighting never compound.
class LightingSchedule {
 public:
  LightingSchedule(const Perturbations& p, const mjModel* m);
  void ApplyTeach(mjModel* m, mjData* d) const;
  void Apply(mjModel* m, mjData* d, double t) const;

 private:
  struct State;  // per-light gains and poses
  void Write(mjModel* m, mjData* d, const State& s) const;
  void Accumulate(const LightingEvent& e, int index, double weight, bool sine_phase, double t,
                  State* s) const;
  std::vector<int> Targets(const LightingEvent& e) const;  // light ids; -1 = headlight

  std::vector<LightingEvent> run_, teach_;
  int nlight_ = 0;
  std::vector<float> diffuse0_, ambient0_, specular0_;  // nlight x 3
  std::vector<double> pos0_, dir0_;                     // nlight x 3
  float head_diffuse0_[3], head_ambient0_[3], head_specular0_[3];
};

// Target material (material.cc): specular, shininess, reflectance of the target's geom material,
// in the desired image and during the run alike.
void ApplyMaterial(const MaterialPerturbation& p, mjModel* m);

// Moving occluders (occluders.cc) in the mocap slots "occluder0".."occluderN-1" of the scene.
class OccluderSet {
 public:
  OccluderSet(const std::vector<Occluder>& occluders, mjModel* m);
  void Hide(mjModel* m, mjData* d) const;              // all slots out of sight (teach)
  void Apply(mjModel* m, mjData* d, double t) const;   // positions along the paths, unused hidden
  static int CountSlots(const mjModel* m);

 private:
  void Place(mjModel* m, mjData* d, int slot, const double pos[3]) const;
  std::vector<Occluder> occluders_;
  std::vector<int> body_, geom_, mocap_;
};
// Linear interpolation along a path, held at the ends.
Eigen::Vector3d PathPosition(const std::vector<OccluderWaypoint>& path, double t);

// Rectangles painted over the target's texture (static_occlusion.cc): painted during the run,
// original in the desired image. Set() returns the texture id to re-upload, or -1 when unchanged.
class TexturePainter {
 public:
  TexturePainter(const std::vector<StaticOcclusion>& rects, const mjModel* m);
  int Set(mjModel* m, bool painted);

 private:
  int texid_ = -1;
  bool painted_ = false;
  std::vector<unsigned char> original_, occluded_;
};

// The sensor (sensor_model.cc): blur, vignetting, noise, quantisation, latency, in that order.
class SensorModel {
 public:
  explicit SensorModel(const SensorPerturbation& p);
  GrayImage Process(const GrayImage& rendered);
  bool identity() const;

 private:
  SensorPerturbation p_;
  std::mt19937_64 rng_;
  std::deque<GrayImage> queue_;
  GrayImage vignette_;  // per-pixel factor, built for the first image size
};
GrayImage GaussianBlur(const GrayImage& in, double sigma);
GrayImage VignettingFactor(int width, int height, double corner_darkening);

// Calibration errors (calibration.cc).
Intrinsics PerturbIntrinsics(const CalibrationPerturbation& c, const Intrinsics& truth);
Eigen::Matrix3d HandEyeRotation(const CalibrationPerturbation& c);

}  // namespace pmvs
