// The depth sensor, in this order: the range limits (no return, 0, outside [min_range_m,
// max_range_m]), no return at depth edges (edge_jump_m) and at grazing incidence (grazing_deg),
// the misregistration (rotation_deg and
// shift_px, nearest pixel), noise of sigma = noise_z2 Z^2 on each return (seeded std::mt19937_64:
// a seed gives bit-identical maps), quantisation of Z, then a latency queue of k frames. Pixels
// without a return stay 0. The desired view's map at teach goes through the same chain but the
// latency, with noise from a second stream of the same seed.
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
  DepthSensor(const DepthSensorPerturbation& p, const Intrinsics& k)
      : p_(p), k_(k), rng_(p.seed), taught_rng_(p.seed ^ 0x9e3779b97f4a7c15ull) {}
  // Both sides of a jump of more than edge_jump_m between 4-neighbours lose their return (a
  // neighbour without a return counts as a jump).
  void DropEdges(DepthImage* depth) const {
    const DepthImage in = *depth;
    const int H = static_cast<int>(in.rows()), W = static_cast<int>(in.cols());
    const float jump = static_cast<float>(p_.edge_jump_m);
    for (int v = 0; v < H; ++v)
      for (int u = 0; u < W; ++u) {
        const float z = in(v, u);
        if (!(z > 0)) continue;
        bool edge = false;
        const int du[4] = {1, -1, 0, 0}, dv[4] = {0, 0, 1, -1};
        for (int k = 0; k < 4 && !edge; ++k) {
          const int uu = u + du[k], vv = v + dv[k];
          if (uu < 0 || vv < 0 || uu >= W || vv >= H) continue;
          const float n = in(vv, uu);
          edge = !(n > 0) || std::abs(n - z) > jump;
        }
        if (edge) (*depth)(v, u) = 0;
      }
  }
  // The incidence angle theta at a pixel: P = Z (x, y, 1) back-projected, the surface's normal
  // n = (P(u+1) - P(u-1)) x (P(v+1) - P(v-1)) (one-sided beside a pixel without a return), and
  // cos theta = |n . P| / (|n| |P|). The pixel loses its return where theta > grazing_deg; one
  // without a neighbour along u or along v keeps it (its edge is edge_jump_m's).
  void DropGrazing(DepthImage* depth) const {
    const DepthImage in = *depth;
    const int H = static_cast<int>(in.rows()), W = static_cast<int>(in.cols());
    const double cos_max = std::cos(p_.grazing_deg * M_PI / 180);
    auto point = [&](int v, int u) {
      const double z = in(v, u);
      return Eigen::Vector3d(k_.x(u) * z, k_.y(v) * z, z);
    };
    auto valid = [&](int v, int u) { return u >= 0 && v >= 0 && u < W && v < H && in(v, u) > 0; };
    // The difference across (v, u) along (dv, du): central, one-sided, or none (false).
    auto tangent = [&](int v, int u, int dv, int du, Eigen::Vector3d* t) {
      const bool a = valid(v + dv, u + du), b = valid(v - dv, u - du);
      if (!a && !b) return false;
      *t = (a ? point(v + dv, u + du) : point(v, u)) - (b ? point(v - dv, u - du) : point(v, u));
      return true;
    };
    for (int v = 0; v < H; ++v)
      for (int u = 0; u < W; ++u) {
        if (!(in(v, u) > 0)) continue;
        Eigen::Vector3d tu, tv;
        if (!tangent(v, u, 0, 1, &tu) || !tangent(v, u, 1, 0, &tv)) continue;
        const Eigen::Vector3d n = tu.cross(tv), P = point(v, u);
        if (std::abs(n.dot(P)) < cos_max * n.norm() * P.norm()) (*depth)(v, u) = 0;
      }
  }
  // (u, v) <- the true map at R^-1 ((u, v) - c - shift) + c, nearest pixel, c the image centre.
  void Misregister(DepthImage* depth) const {
    const DepthImage in = *depth;
    const int H = static_cast<int>(in.rows()), W = static_cast<int>(in.cols());
    const double cu = 0.5 * (W - 1), cv = 0.5 * (H - 1), a = p_.rotation_deg * M_PI / 180;
    const double c = std::cos(a), s = std::sin(a);
    for (int v = 0; v < H; ++v)
      for (int u = 0; u < W; ++u) {
        const double x = u - cu - p_.shift_px[0], y = v - cv - p_.shift_px[1];
        const int su = static_cast<int>(std::lround(c * x + s * y + cu));
        const int sv = static_cast<int>(std::lround(-s * x + c * y + cv));
        (*depth)(v, u) = su >= 0 && sv >= 0 && su < W && sv < H ? in(sv, su) : 0.0f;
      }
  }

  void ProcessDepth(DepthImage* depth, int) override {
    Sense(depth, rng_);
    if (p_.latency_frames <= 0) return;
    queue_.push_back(*depth);
    while (static_cast<int>(queue_.size()) > p_.latency_frames + 1) queue_.pop_front();
    *depth = queue_.front();  // k frames old (the first frame until k frames have passed)
  }
  void ProcessTaughtDepth(DepthImage* depth) override { Sense(depth, taught_rng_); }

 private:
  // Everything but the latency, in the order of the file's comment.
  void Sense(DepthImage* depth, std::mt19937_64& rng) const {
    if (p_.edge_jump_m > 0) DropEdges(depth);
    if (p_.grazing_deg < 90) DropGrazing(depth);
    if (p_.shift_px[0] != 0 || p_.shift_px[1] != 0 || p_.rotation_deg != 0) Misregister(depth);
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
      if (p_.noise_z2 > 0) d += p_.noise_z2 * d * d * n(rng);
      if (q > 0) d = q * std::round(d / q);
      z[i] = d > 0 ? static_cast<float>(d) : 0.0f;
    }
  }

  DepthSensorPerturbation p_;
  Intrinsics k_;  // the rendered camera's, whose rays the grazing angle is measured against
  std::mt19937_64 rng_, taught_rng_;  // the frames' noise, the taught view's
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
    m.Double("edge_jump_m", s.edge_jump_m, NonNegative());
    m.Numbers("shift_px", s.shift_px, 2, AnyFinite(), false);
    m.Double("rotation_deg", s.rotation_deg, AnyFinite());
    m.Double("grazing_deg", s.grazing_deg, Range{0, 90, true, false, "must be a number in (0, 90]"});
    m.Check(s.max_range_m == 0 || s.max_range_m >= s.min_range_m, "max_range_m",
            "must be at least min_range_m (or 0 for no limit)");
  });
}

std::unique_ptr<Perturbation> MakeDepthSensor(const Perturbations& p,
                                              const PerturbationContext& ctx, PerturbedWorld*) {
  const DepthSensorPerturbation& d = p.depth_sensor;
  if (d.noise_z2 == 0 && d.quantize_mm == 0 && d.min_range_m == 0 && d.max_range_m == 0 &&
      d.latency_frames == 0 && d.edge_jump_m == 0 && d.shift_px[0] == 0 && d.shift_px[1] == 0 &&
      d.rotation_deg == 0 && d.grazing_deg == 90) {
    return nullptr;
  }
  return std::make_unique<DepthSensor>(d, ctx.camera);
}

}  // namespace pmvs
