#include "features/gaussian_mixture.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "core/error.h"
#include "features/dense_feature.h"
#include "features/dense_kernels.h"

namespace pmvs {
namespace {

constexpr double kScale = 1.0 / 255.0;  // intensities on [0, 1]

// g1(d) = c exp(-d^2 / (2 lambda^2)) / (sqrt(2 pi) lambda) and, when h, its derivative in lambda
// (times c), g1 (d^2 / lambda^3 - 1 / lambda), for d = -R..R (docs/direct_laws.md, "Photometric
// Gaussian mixtures").
void Kernels(double lambda, double c, std::vector<double>& g, std::vector<double>* h) {
  const int R = MixtureRadius(lambda);
  g.resize(2 * R + 1);
  if (h) h->resize(2 * R + 1);
  const double n = c / (std::sqrt(2 * M_PI) * lambda);
  for (int d = -R; d <= R; ++d) {
    g[d + R] = n * std::exp(-0.5 * d * d / (lambda * lambda));
    if (h) (*h)[d + R] = g[d + R] * (d * d / (lambda * lambda * lambda) - 1.0 / lambda);
  }
}

void Prepare(const MixtureGrid& grid, int R, MixtureWorkspace& ws) {
  ws.grid_rows.resize(grid.rows);
  for (int r = 0; r < grid.rows; ++r) ws.grid_rows[r] = grid.v(r);
  ws.scratch.resize(2 * (grid.step * grid.cols + 2 * R + 1));
}

// rows(r, R + u) = sum_dv k(dv) in(v_r + dv, u) over the domain (zero within the photometric
// margin), padded with R zeros on each side.
void VerticalPass(const GrayImage& in, const std::vector<double>& k, const MixtureGrid& g,
                  MixtureWorkspace& ws, ImageD& rows) {
  const int R = static_cast<int>(k.size() / 2), W = static_cast<int>(in.cols());
  rows.resize(g.rows, W + 2 * R);
  dense_kernels::ActiveKernels().vertical(in.data(), W, W, static_cast<int>(in.rows()),
                                          kPhotometricMargin, ws.grid_rows.data(), g.rows,
                                          k.data(), R, R, rows.data(), rows.cols());
}

// out[r cols + c] (+)= sum_du k(du) rows(r, R + u_c + du).
void HorizontalPass(const ImageD& rows, const std::vector<double>& k, const MixtureGrid& g,
                    MixtureWorkspace& ws, double* out, bool add) {
  const int R = static_cast<int>(k.size() / 2);
  dense_kernels::ActiveKernels().horizontal(rows.data(), rows.cols(), g.rows, k.data(), R,
                                            g.border, g.step, g.cols, out, g.cols, add,
                                            ws.scratch.data());
}

void Check(const GrayImage& I, double lambda, const MixtureGrid& grid) {
  if (!(lambda > 0) || !std::isfinite(lambda)) {
    throw MathError("gaussian mixture: the spread must be a positive finite number of pixels");
  }
  if (I.cols() != grid.width || I.rows() != grid.height) {
    throw MathError("gaussian mixture: image size changed since teach");
  }
}

}  // namespace

MixtureGrid MakeMixtureGrid(int width, int height, int border, int step) {
  if (border < kPhotometricMargin || 2 * border >= width || 2 * border >= height || step < 1) {
    throw InputError("servo.pgm.border_px: " + std::to_string(border) + " must be >= " +
                     std::to_string(kPhotometricMargin) + " and leave pixels in a " +
                     std::to_string(width) + "x" + std::to_string(height) + " image");
  }
  MixtureGrid g;
  g.width = width;
  g.height = height;
  g.border = border;
  g.step = step;
  g.cols = (width - 2 * border - 1) / step + 1;
  g.rows = (height - 2 * border - 1) / step + 1;
  return g;
}

int MixtureGridStep(double lambda) { return std::max(1, static_cast<int>(std::floor(lambda / 2))); }

int MixtureRadius(double lambda) { return static_cast<int>(std::ceil(4 * lambda)); }

void MixtureValues(const GrayImage& I, double lambda, const MixtureGrid& grid,
                   MixtureWorkspace& ws, Eigen::VectorXd& G) {
  Check(I, lambda, grid);
  Kernels(lambda, 1.0, ws.g, nullptr);
  Prepare(grid, MixtureRadius(lambda), ws);
  std::vector<double> gv(ws.g);  // the vertical kernel carries the intensity scale
  for (double& x : gv) x *= kScale;
  VerticalPass(I, gv, grid, ws, ws.rows_g);
  G.resize(grid.size());
  HorizontalPass(ws.rows_g, ws.g, grid, ws, G.data(), false);
}

MixtureJet ComputeMixtureJet(const GrayImage& I, const Intrinsics& k, const InverseDepth& zi,
                             double lambda, const MixtureGrid& grid) {
  MixtureWorkspace ws;
  return ComputeMixtureJet(I, k, zi, lambda, grid, ws);
}

MixtureJet ComputeMixtureJet(const GrayImage& I, const Intrinsics& k, const InverseDepth& zi,
                             double lambda, const MixtureGrid& grid, MixtureWorkspace& ws) {
  Check(I, lambda, grid);
  std::vector<double> gs, hs;
  Kernels(lambda, 1.0, ws.g, &ws.h);
  Kernels(lambda, kScale, gs, &hs);  // the vertical kernels carry the intensity scale
  Prepare(grid, MixtureRadius(lambda), ws);
  VerticalPass(I, gs, grid, ws, ws.rows_g);
  VerticalPass(I, hs, grid, ws, ws.rows_h);
  MixtureJet j;
  j.G.resize(grid.size());
  j.dG.resize(grid.size());
  HorizontalPass(ws.rows_g, ws.g, grid, ws, j.G.data(), false);
  // d(g1(du) g1(dv)) / dlambda = h1(du) g1(dv) + g1(du) h1(dv)
  HorizontalPass(ws.rows_g, ws.h, grid, ws, j.dG.data(), false);
  HorizontalPass(ws.rows_h, ws.g, grid, ws, j.dG.data(), true);
  ComputePhotometricInteraction(I, k, zi, kScale, ws.interaction);
  j.L.resize(grid.size(), 6);
  for (int c = 0; c < 6; ++c) {
    VerticalPass(ws.interaction[c], ws.g, grid, ws, ws.rows_g);
    HorizontalPass(ws.rows_g, ws.g, grid, ws, j.L.col(c).data(), false);
  }
  return j;
}

DenseFeatureValue DenseGaussianMixture(const GrayImage& I, const Intrinsics& k,
                                       const InverseDepth& zi, const DenseSettings& p) {
  const MixtureGrid grid =
      MakeMixtureGrid(I.cols(), I.rows(), p.border_px, MixtureGridStep(p.lambda_px));
  MixtureJet j = ComputeMixtureJet(I, k, zi, p.lambda_px, grid);
  return {std::move(j.G), std::move(j.L)};
}

}  // namespace pmvs
