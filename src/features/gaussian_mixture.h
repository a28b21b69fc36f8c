// Photometric Gaussian mixtures (Crombez, Mouaddib, Caron, Chaumette, "Visual servoing with
// photometric Gaussian mixtures as dense feature", IEEE T-RO 2019): every pixel i of the domain
// (features/photometric_interaction.h) is a 2D Gaussian of spread lambda (in pixels) centred on it
// and weighted by its intensity I_i on [0, 1]; the feature is the mixture sampled at the points u_g
// of a grid of the image,
//   G(u_g) = sum_i I_i g(u_i - u_g),  g(d) = exp(-|d|^2 / (2 lambda^2)) / (2 pi lambda^2),
// computed by separable filtering (g(d) = g1(du) g1(dv)), the kernel cut at R = ceil(4 lambda).
// Its interaction matrix is the same filter applied to the pixels' photometric interaction,
//   L_G(u_g) = sum_i g(u_i - u_g) L_I(u_i),
// and its derivative in the spread is the filter with dg/dlambda = g (|d|^2 / lambda^3 - 2 / lambda).
// docs/direct_laws.md, "Photometric Gaussian mixtures", derives both and says where pmvs departs
// from the paper.
#pragma once
#include <Eigen/Core>
#include <array>
#include <vector>

#include "core/image.h"
#include "core/intrinsics.h"
#include "core/inverse_depth.h"
#include "features/photometric_interaction.h"

namespace pmvs {

// The sample points u_g = (border + step c, border + step r), c < cols, r < rows: every step-th
// pixel of the image minus a border.
struct MixtureGrid {
  int width = 0, height = 0;  // image size
  int border = 0, step = 1;
  int cols = 0, rows = 0;
  int u(int c) const { return border + step * c; }
  int v(int r) const { return border + step * r; }
  int size() const { return cols * rows; }
};

// Throws InputError (naming servo.pgm.border_px) when the border leaves no sample or is narrower
// than the photometric margin.
MixtureGrid MakeMixtureGrid(int width, int height, int border, int step);

// The grid step that keeps every sample of a mixture of spread lambda: floor(lambda / 2), at least
// 1. docs/direct_laws.md, "The sampling grid".
int MixtureGridStep(double lambda);

// The kernel's half width, ceil(4 lambda).
int MixtureRadius(double lambda);

struct MixtureJet {
  Eigen::VectorXd G;   // sample (r, c) at r * cols + c
  Eigen::VectorXd dG;  // dG / dlambda, per pixel of spread
  Eigen::MatrixXd L;   // one row of L_G per sample (vx vy vz wx wy wz)
};

// Buffers reused from frame to frame (the filter's intermediate rows, kernels, scratch).
struct MixtureWorkspace {
  ImageD rows_g, rows_h;
  std::array<GrayImage, 6> interaction;  // L_I, in float
  std::vector<double> g, h, scratch;
  std::vector<int> grid_rows;
};

// G only: the per-frame feature. lambda > 0 in pixels; I in gray levels (0..255).
void MixtureValues(const GrayImage& I, double lambda, const MixtureGrid& grid,
                   MixtureWorkspace& ws, Eigen::VectorXd& G);

// G, dG / dlambda and L_G for the depth zi (the plane 1/Z = A x + B y + C or a depth image).
MixtureJet ComputeMixtureJet(const GrayImage& I, const Intrinsics& k, const InverseDepth& zi,
                             double lambda, const MixtureGrid& grid);
// The same with the caller's buffers.
MixtureJet ComputeMixtureJet(const GrayImage& I, const Intrinsics& k, const InverseDepth& zi,
                             double lambda, const MixtureGrid& grid, MixtureWorkspace& ws);

}  // namespace pmvs
