// The photometric interaction of every pixel, L_I = -grad(I)^T L_x (Collewet & Marchand 2011,
// eq. 13: the luminance law's row, features/luminance.h), kept as six images, one per DOF, for the
// dense features that sum it against a weight: discrete orthogonal moments
// (features/orthogonal_moments.h) and photometric Gaussian mixtures
// (features/gaussian_mixture.h). docs/direct_laws.md, "The photometric interaction".
//
// The gradient is the sixth-order central difference
//   dI/du = (45 (I(u+1) - I(u-1)) - 9 (I(u+2) - I(u-2)) + (I(u+3) - I(u-3))) / 60,
// whose response i w (1 - w^6 / 140 + ...) is exact to 2e-3 up to w = 0.8 rad/px. The luminance
// law's filter (ViSP's, DerivativeU) smooths: its response is i w (1 - 0.49 w^2 + ...), 0.5 % low at
// a period of 100 px, which the finite-difference checks of these sums would see.
#pragma once
#include <Eigen/Core>
#include <array>

#include "core/image.h"
#include "core/intrinsics.h"
#include "core/inverse_depth.h"

namespace pmvs {

// Row-major double image; row v, column u.
using ImageD = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// The derivative's half width: L_I is zero within this many pixels of the image border, and the
// dense features sum over the pixels beyond it (the domain).
constexpr int kPhotometricMargin = 3;

struct PhotometricInteraction {
  std::array<ImageD, 6> column;  // column[k](v, u): L_I's entry for DOF k (vx vy vz wx wy wz)
};

// I scaled by `scale` (1/255: intensities on [0, 1]), the depth the plane 1/Z = A x + B y + C or
// a depth image (core/inverse_depth.h).
PhotometricInteraction ComputePhotometricInteraction(const GrayImage& I, const Intrinsics& k,
                                                     const InverseDepth& zi, double scale);
// The same in float, into buffers that are reused when they have the image's size (the Gaussian
// mixture's Jacobian, recomputed as its spread changes).
void ComputePhotometricInteraction(const GrayImage& I, const Intrinsics& k, const InverseDepth& zi,
                                   double scale, std::array<GrayImage, 6>& columns);

}  // namespace pmvs
