// The sensor: Gaussian blur (optics), vignetting (cos^4-like radial falloff), additive Gaussian
// noise (seeded std::mt19937_64, so a seed gives bit-identical images), 8-bit quantisation
// (rounding and clipping to 0..255), then a latency queue of k frames.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>
#include <random>

#include "perturb/perturbation.h"
#include "perturb/perturbations.h"
#include "schema/fields.h"

namespace pmvs {
namespace {

// Blur, vignetting, noise, quantisation, latency, in that order.
class SensorModel : public Perturbation {
 public:
  explicit SensorModel(const SensorPerturbation& p);
  void ProcessImage(GrayImage* image, int) override { *image = Process(*image); }

 private:
  GrayImage Process(const GrayImage& rendered);
  bool identity() const;
  SensorPerturbation p_;
  std::mt19937_64 rng_;
  std::deque<GrayImage> queue_;
  GrayImage vignette_;  // per-pixel factor, built for the first image size
};

GrayImage GaussianBlur(const GrayImage& in, double sigma) {
  if (!(sigma > 0)) return in;
  const int r = std::max(1, static_cast<int>(std::ceil(3 * sigma)));
  std::vector<float> k(2 * r + 1);
  double sum = 0;
  for (int i = -r; i <= r; ++i)
    sum += k[i + r] = static_cast<float>(std::exp(-0.5 * i * i / (sigma * sigma)));
  for (float& v : k) v = static_cast<float>(v / sum);
  const int H = in.rows(), W = in.cols();
  GrayImage tmp(H, W), out(H, W);
  for (int y = 0; y < H; ++y) {  // horizontal, borders replicated
    for (int x = 0; x < W; ++x) {
      float acc = 0;
      for (int i = -r; i <= r; ++i) acc += k[i + r] * in(y, std::clamp(x + i, 0, W - 1));
      tmp(y, x) = acc;
    }
  }
  for (int y = 0; y < H; ++y) {  // vertical
    for (int x = 0; x < W; ++x) {
      float acc = 0;
      for (int i = -r; i <= r; ++i) acc += k[i + r] * tmp(std::clamp(y + i, 0, H - 1), x);
      out(y, x) = acc;
    }
  }
  return out;
}

GrayImage VignettingFactor(int width, int height, double v) {
  // factor(r) = cos^4(atan(r / f)), f chosen so that the corner factor is 1 - v.
  const double cx = 0.5 * (width - 1), cy = 0.5 * (height - 1);
  const double rc = std::hypot(cx, cy);
  const double corner = std::max(1e-6, 1.0 - v);
  const double theta_c = std::acos(std::pow(corner, 0.25));
  const double f = rc / std::tan(std::max(theta_c, 1e-9));
  GrayImage out(height, width);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const double c = f / std::sqrt(f * f + (x - cx) * (x - cx) + (y - cy) * (y - cy));
      out(y, x) = static_cast<float>(c * c * c * c);
    }
  }
  return out;
}

SensorModel::SensorModel(const SensorPerturbation& p) : p_(p), rng_(p.seed) {}

bool SensorModel::identity() const {
  return p_.noise_sigma == 0 && !p_.quantize && p_.blur_sigma_px == 0 && p_.vignetting == 0 &&
         p_.latency_frames == 0;
}

GrayImage SensorModel::Process(const GrayImage& rendered) {
  if (identity()) return rendered;
  GrayImage img = GaussianBlur(rendered, p_.blur_sigma_px);
  if (p_.vignetting > 0) {
    if (vignette_.rows() != img.rows() || vignette_.cols() != img.cols()) {
      vignette_ = VignettingFactor(img.cols(), img.rows(), p_.vignetting);
    }
    img *= vignette_;
  }
  if (p_.noise_sigma > 0) {
    // Zero-mean noise on the float image (no clipping unless quantised: a dark-level-subtracted
    // sensor), so the moments stay unbiased.
    std::normal_distribution<double> n(0.0, p_.noise_sigma);
    float* px = img.data();
    for (Eigen::Index i = 0; i < img.size(); ++i) px[i] += static_cast<float>(n(rng_));
  }
  if (p_.quantize) img = img.round().max(0.0f).min(255.0f);
  if (p_.latency_frames <= 0) return img;
  queue_.push_back(std::move(img));
  while (static_cast<int>(queue_.size()) > p_.latency_frames + 1) queue_.pop_front();
  return queue_.front();  // k frames old (the first frame until k frames have passed)
}

}  // namespace

void SensorFields(FieldVisitor& v, const std::string& name, SensorPerturbation& s) {
  v.Map(name, [&](FieldVisitor& m) {
    m.Double("noise_sigma", s.noise_sigma, NonNegative());
    m.Bool("quantize", s.quantize);
    m.Double("blur_sigma_px", s.blur_sigma_px, NonNegative());
    m.Double("vignetting", s.vignetting, Fraction());
    m.Int("latency_frames", s.latency_frames, 0, 1000);
    m.Int("seed", s.seed, 0, INT32_MAX);
  });
}

std::unique_ptr<Perturbation> MakeSensor(const Perturbations& p, const PerturbationContext&,
                                         PerturbedWorld*) {
  return std::make_unique<SensorModel>(p.sensor);
}

}  // namespace pmvs
