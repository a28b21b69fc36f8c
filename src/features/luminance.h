// The pure-luminance feature of Collewet & Marchand (2011): s = the image intensities I(u, v) over
// the image minus a border, and L_I = -grad(I)^T L_x (eq. 12-13) with 1/Z = A x + B y + C, or the
// inverse of a depth image's Z at each pixel (core/inverse_depth.h).
// Gradients use ViSP's 7-tap derivative filter (vpImageFilter::derivativeFilterX/Y) scaled by
// the focal lengths, so I_x = fx dI/du is the gradient on the normalised plane.
#pragma once
#include <Eigen/Core>

#include "core/image.h"
#include "core/intrinsics.h"
#include "core/inverse_depth.h"

namespace pmvs {

struct LuminanceFeature {
  Eigen::VectorXd s;  // intensities, row by row, of the pixels inside the border
  Eigen::MatrixXd L;  // one row of eq. (13) per pixel
};

// One row of eq. (13), L_I = -grad(I)^T L_x, at (x, y) with the gradient (Ix, Iy) on the
// normalised plane and the inverse depth zi: row[0..5] for vx vy vz wx wy wz.
inline void LuminanceRow(double x, double y, double Ix, double Iy, double zi, double row[6]) {
  row[0] = Ix * zi;
  row[1] = Iy * zi;
  row[2] = -(x * Ix + y * Iy) * zi;
  row[3] = -x * y * Ix - (1 + y * y) * Iy;
  row[4] = (1 + x * x) * Ix + x * y * Iy;
  row[5] = x * Iy - y * Ix;
}

// ViSP's derivative filter at pixel (u, v); needs 3 pixels of margin.
double DerivativeU(const GrayImage& I, int u, int v);
double DerivativeV(const GrayImage& I, int u, int v);

// Throws InputError when the border leaves no pixel or is smaller than the filter's 3 pixels.
LuminanceFeature ComputeLuminance(const GrayImage& I, const Intrinsics& k, const InverseDepth& zi,
                                  int border);

// Intensities only (for the current image when L is taken at the desired pose).
Eigen::VectorXd LuminanceValues(const GrayImage& I, int border);

}  // namespace pmvs
