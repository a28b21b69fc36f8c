// The depth sensor: the range limits (no return, 0, outside [min_range_m, max_range_m]), noise of
// sigma = noise_z2 Z^2 on each return (seeded std::mt19937_64: a seed gives bit-identical maps),
// quantisation of Z, then a latency queue of k frames. Pixels without a return stay 0.
#include <cmath>
#include <deque>
#include <random>

#include "perturb/perturbation.h"
#include "perturb/perturbations.h"
#include "schema/fields.h"

namespace pmvs {
namespace {

class DepthSensor : public Perturbation {
 public:
  explicit DepthSensor(const DepthSensorPerturbation& p) : p_(p), rng_(p.seed) {}
  void ProcessDepth(DepthImage* depth, int) override {
    float* z = depth->data();
    std::normal_distribution<double> n(0.0, 1.0);
    const double q = p_.quantize_mm / 1000.0;
    for (Eigen::Index i = 0; i < depth->size(); ++i) {
      double d = z[i];
      if (!(d > 0)) continue;  // no return
      if ((p_.min_range_m > 0 && d < p_.min_range_m) || (p_.max_range_m > 0 && d > p_.max_range_m)) {
        z[i] = 0;
        continue;
      }
      if (p_.noise_z2 > 0) d += p_.noise_z2 * d * d * n(rng_);
      if (q > 0) d = q * std::round(d / q);
      z[i] = d > 0 ? static_cast<float>(d) : 0.0f;
    }
    if (p_.latency_frames <= 0) return;
    queue_.push_back(*depth);
    while (static_cast<int>(queue_.size()) > p_.latency_frames + 1) queue_.pop_front();
    *depth = queue_.front();  // k frames old (the first frame until k frames have passed)
  }

 private:
  DepthSensorPerturbation p_;
  std::mt19937_64 rng_;
  std::deque<DepthImage> queue_;
};

}  // namespace

void DepthSensorFields(FieldVisitor& v, const std::string& name, DepthSensorPerturbation& s) {
  v.Map(name, [&](FieldVisitor& m) {
    m.Double("noise_z2", s.noise_z2, NonNegative());
    m.Double("quantize_mm", s.quantize_mm, NonNegative());
    m.Double("min_range_m", s.min_range_m, NonNegative());
    m.Double("max_range_m", s.max_range_m, NonNegative());
    m.Int("latency_frames", s.latency_frames, 0, 1000);
    m.Int("seed", s.seed, 0, INT32_MAX);
    m.Check(s.max_range_m == 0 || s.max_range_m >= s.min_range_m, "max_range_m",
            "must be at least min_range_m (or 0 for no limit)");
  });
}

std::unique_ptr<Perturbation> MakeDepthSensor(const Perturbations& p, const PerturbationContext&,
                                              PerturbedWorld*) {
  const DepthSensorPerturbation& d = p.depth_sensor;
  if (d.noise_z2 == 0 && d.quantize_mm == 0 && d.min_range_m == 0 && d.max_range_m == 0 &&
      d.latency_frames == 0) {
    return nullptr;
  }
  return std::make_unique<DepthSensor>(d);
}

}  // namespace pmvs
