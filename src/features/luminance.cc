#include "features/luminance.h"

#include <cmath>
#include <string>
#include <utility>

#include "core/error.h"
#include "features/dense_feature.h"

namespace pmvs {
namespace {

void CheckBorder(const GrayImage& I, int border) {
  if (border < 3 || 2 * border >= I.cols() || 2 * border >= I.rows()) {
    throw InputError("luminance: border " + std::to_string(border) +
                     " px must be >= 3 (the derivative filter's half width) and leave pixels in a " +
                     std::to_string(I.cols()) + "x" + std::to_string(I.rows()) + " image");
  }
}

}  // namespace

double DerivativeU(const GrayImage& I, int u, int v) {
  return (2047.0 * (I(v, u + 1) - I(v, u - 1)) + 913.0 * (I(v, u + 2) - I(v, u - 2)) +
          112.0 * (I(v, u + 3) - I(v, u - 3))) /
         8418.0;
}

double DerivativeV(const GrayImage& I, int u, int v) {
  return (2047.0 * (I(v + 1, u) - I(v - 1, u)) + 913.0 * (I(v + 2, u) - I(v - 2, u)) +
          112.0 * (I(v + 3, u) - I(v - 3, u))) /
         8418.0;
}

Eigen::VectorXd LuminanceValues(const GrayImage& I, int border) {
  CheckBorder(I, border);
  const int w = I.cols() - 2 * border, h = I.rows() - 2 * border;
  Eigen::VectorXd s(static_cast<Eigen::Index>(w) * h);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) s(v * w + u) = I(v + border, u + border);
  return s;
}

LuminanceFeature ComputeLuminance(const GrayImage& I, const Intrinsics& k, const InverseDepth& zi,
                                  int border) {
  ValidateIntrinsics(k);
  LuminanceFeature f;
  f.s = LuminanceValues(I, border);
  f.L.resize(f.s.size(), 6);
  const int w = I.cols() - 2 * border;
  for (int v = border; v < I.rows() - border; ++v) {
    const double y = k.y(v);
    for (int u = border; u < I.cols() - border; ++u) {
      const double x = k.x(u);
      const double Ix = k.fx * DerivativeU(I, u, v), Iy = k.fy * DerivativeV(I, u, v);
      double row[6] = {0, 0, 0, 0, 0, 0};  // eq. (13); a pixel without a depth return: left out
      const double z = zi(u, v, x, y);
      if (!std::isnan(z)) LuminanceRow(x, y, Ix, Iy, z, row);
      for (int j = 0; j < 6; ++j) f.L((v - border) * w + (u - border), j) = row[j];
    }
  }
  return f;
}

DenseFeatureValue DenseLuminance(const GrayImage& I, const Intrinsics& k, const InverseDepth& zi,
                                 const DenseSettings& p) {
  LuminanceFeature f = ComputeLuminance(I, k, zi, p.border_px);
  return {std::move(f.s), std::move(f.L)};
}

}  // namespace pmvs
