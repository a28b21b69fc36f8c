// The portable moment kernels (moment_kernels.h): plain loops, the reference the SIMD sets are
// tested against bit for bit. Built with -ffp-contract=off (CMakeLists.txt) so that every fused
// multiply-add is the explicit std::fma of the canonical order, under any -march.
#include <cmath>
#include <cstring>

#include "moments/moment_kernels.h"

namespace pmvs::moment_kernels {

// Pascal's triangle, C(i, l) for i < 16, l <= 12.
const std::int32_t kTileBinom[kTile][kMaxOrder + 1] = {
    {1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0},
    {1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0},
    {1, 2, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0},
    {1, 3, 3, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0},
    {1, 4, 6, 4, 1, 0, 0, 0, 0, 0, 0, 0, 0},
    {1, 5, 10, 10, 5, 1, 0, 0, 0, 0, 0, 0, 0},
    {1, 6, 15, 20, 15, 6, 1, 0, 0, 0, 0, 0, 0},
    {1, 7, 21, 35, 35, 21, 7, 1, 0, 0, 0, 0, 0},
    {1, 8, 28, 56, 70, 56, 28, 8, 1, 0, 0, 0, 0},
    {1, 9, 36, 84, 126, 126, 84, 36, 9, 1, 0, 0, 0},
    {1, 10, 45, 120, 210, 252, 210, 120, 45, 10, 1, 0, 0},
    {1, 11, 55, 165, 330, 462, 462, 330, 165, 55, 11, 1, 0},
    {1, 12, 66, 220, 495, 792, 924, 792, 495, 220, 66, 12, 1},
    {1, 13, 78, 286, 715, 1287, 1716, 1716, 1287, 715, 286, 78, 13},
    {1, 14, 91, 364, 1001, 2002, 3003, 3432, 3003, 2002, 1001, 364, 91},
    {1, 15, 105, 455, 1365, 3003, 5005, 6435, 6435, 5005, 3003, 1365, 455},
};

namespace {

int Min(int a, int b) { return a < b ? a : b; }

// Accumulate in natural column order into scratch, then scatter to slot order.
void Vertical8(const std::uint8_t* first_row, std::ptrdiff_t stride, int rows, int w, int n,
               std::int32_t* A, std::int32_t* scratch) {
  std::memset(scratch, 0, sizeof(std::int32_t) * static_cast<std::size_t>(n + 1) * w);
  for (int i = 0; i < rows; ++i) {
    const std::uint8_t* r = first_row + i * stride;
    for (int l = 0; l <= Min(n, i); ++l) {
      const std::int32_t c = kTileBinom[i][l];
      std::int32_t* a = scratch + static_cast<std::size_t>(l) * w;
      for (int u = 0; u < w; ++u) a[u] += c * r[u];
    }
  }
  for (int l = 0; l <= n; ++l) {
    const std::int32_t* src = scratch + static_cast<std::size_t>(l) * w;
    std::int32_t* dst = A + static_cast<std::size_t>(l) * w;
    for (int u = 0; u < w; ++u) dst[Slot(u, w)] = src[u];
  }
}

void VerticalF(const float* first_row, std::ptrdiff_t stride, int rows, int w, int n, double* A,
               double* scratch) {
  for (std::size_t j = 0; j < static_cast<std::size_t>(n + 1) * w; ++j) scratch[j] = 0.0;
  for (int i = 0; i < rows; ++i) {
    const float* r = first_row + i * stride;
    for (int l = 0; l <= Min(n, i); ++l) {
      const double c = kTileBinom[i][l];
      double* a = scratch + static_cast<std::size_t>(l) * w;
      for (int u = 0; u < w; ++u) a[u] = std::fma(c, static_cast<double>(r[u]), a[u]);
    }
  }
  for (int l = 0; l <= n; ++l) {
    const double* src = scratch + static_cast<std::size_t>(l) * w;
    double* dst = A + static_cast<std::size_t>(l) * w;
    for (int u = 0; u < w; ++u) dst[Slot(u, w)] = src[u];
  }
}

template <typename Acc>
void Horizontal(int np, const Acc* a, const double* X, int w, double* G) {
  const int w8 = w / 8 * 8;
  for (int p = 0; p < np; ++p) {
    const double* x = X + static_cast<std::size_t>(p) * w;
    double l[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    for (int u = 0; u < w8; u += 8) {
      for (int k = 0; k < 8; ++k) l[k] = std::fma(x[u + k], static_cast<double>(a[u + k]), l[k]);
    }
    double g = ((l[0] + l[4]) + (l[2] + l[6])) + ((l[1] + l[5]) + (l[3] + l[7]));
    for (int u = w8; u < w; ++u) g = std::fma(x[u], static_cast<double>(a[u]), g);
    G[p] = g;
  }
}

}  // namespace

const KernelSet kScalarKernels = {"scalar", &Vertical8, &VerticalF, &Horizontal<std::int32_t>,
                                  &Horizontal<double>};

}  // namespace pmvs::moment_kernels
