#include "features/photometric_interaction.h"

#include <cmath>
#include <string>

#include "core/error.h"
#include "features/luminance.h"

namespace pmvs {
namespace {

void CheckSize(const GrayImage& I) {
  if (I.cols() <= 2 * kPhotometricMargin || I.rows() <= 2 * kPhotometricMargin) {
    throw InputError("photometric interaction: a " + std::to_string(I.cols()) + "x" +
                     std::to_string(I.rows()) + " image leaves no pixel inside its " +
                     std::to_string(kPhotometricMargin) + "-pixel margin");
  }
}

// docs/direct_laws.md, "The photometric interaction": the sixth-order central difference.
inline double Central6(float m3, float m2, float m1, float p1, float p2, float p3) {
  return (45.0 * (double(p1) - m1) - 9.0 * (double(p2) - m2) + (double(p3) - m3)) / 60.0;
}

// Fills columns[j](v, u) with L_I's entry j inside the margin and zero in it.
template <class Image>
void Fill(const GrayImage& I, const Intrinsics& k, const InverseDepth& zi, double scale,
          std::array<Image, 6>& columns) {
  CheckSize(I);
  ValidateIntrinsics(k);
  const int m = kPhotometricMargin, W = static_cast<int>(I.cols()), H = static_cast<int>(I.rows());
  for (Image& c : columns) {
    if (c.rows() != H || c.cols() != W) c.resize(H, W);
    c.topRows(m).setZero();
    c.bottomRows(m).setZero();
    c.leftCols(m).setZero();
    c.rightCols(m).setZero();
  }
  for (int v = m; v < H - m; ++v) {
    const double y = k.y(v);
    for (int u = m; u < W - m; ++u) {
      const double x = k.x(u);
      const double Ix = scale * k.fx *
                        Central6(I(v, u - 3), I(v, u - 2), I(v, u - 1), I(v, u + 1), I(v, u + 2),
                                 I(v, u + 3));
      const double Iy = scale * k.fy *
                        Central6(I(v - 3, u), I(v - 2, u), I(v - 1, u), I(v + 1, u), I(v + 2, u),
                                 I(v + 3, u));
      double row[6] = {0, 0, 0, 0, 0, 0};
      const double z = zi(u, v, x, y);
      if (!std::isnan(z)) LuminanceRow(x, y, Ix, Iy, z, row);  // no return: left out
      for (int j = 0; j < 6; ++j) columns[j](v, u) = static_cast<typename Image::Scalar>(row[j]);
    }
  }
}

}  // namespace

PhotometricInteraction ComputePhotometricInteraction(const GrayImage& I, const Intrinsics& k,
                                                     const InverseDepth& zi, double scale) {
  PhotometricInteraction p;
  Fill(I, k, zi, scale, p.column);
  return p;
}

void ComputePhotometricInteraction(const GrayImage& I, const Intrinsics& k, const InverseDepth& zi,
                                   double scale, std::array<GrayImage, 6>& columns) {
  Fill(I, k, zi, scale, columns);
}

}  // namespace pmvs
