#include "core/dark_background.h"

#include <algorithm>
#include <vector>

#include "core/simd_dispatch.h"

namespace pmvs {
namespace {

// One output row from the column sums col[-2 .. W+1] (2 zeros each side) of rows y-2..y+2:
// out = clamp(mean / b - 1, 0, 1) in. The same IEEE operations in every variant below (the file
// is built with -ffp-contract=off), so all give the same image.
struct RowArgs {
  const float* col;       // padded column sums, col[0] is column -2
  const float* in;        // the input row
  const float* inv_cols;  // 1 / (window columns) per x
  float inv_rows, inv_level;
  int W;
  float* out;
};

__attribute__((always_inline)) inline void MaskRowBody(const RowArgs& a) {
  const float* __restrict p = a.col;
  const float* __restrict in = a.in;
  const float* __restrict ic = a.inv_cols;
  float* __restrict o = a.out;
  for (int x = 0; x < a.W; ++x) {
    const float sum = p[x] + p[x + 1] + p[x + 2] + p[x + 3] + p[x + 4];
    const float mean = sum * a.inv_rows * ic[x];
    // w = clamp((mean - b) / b, 0, 1)
    const float t = mean * a.inv_level - 1.0f;
    const float w = t < 0.0f ? 0.0f : (t > 1.0f ? 1.0f : t);
    o[x] = w * in[x];
  }
}
__attribute__((always_inline)) inline void AddRowBody(const float* __restrict row, int W,
                                                      float* __restrict col) {
  for (int x = 0; x < W; ++x) col[x] += row[x];
}

// The same loops compiled for AVX2 and AVX-512 (target attributes; internal linkage, so the
// baseline never calls them unless the CPU has them: core/simd_dispatch.h).
void MaskRowBase(const RowArgs& a) { MaskRowBody(a); }
void AddRowBase(const float* row, int W, float* col) { AddRowBody(row, W, col); }
#if defined(PMVS_X86_KERNELS)
__attribute__((target("avx2"))) void MaskRowAvx2(const RowArgs& a) { MaskRowBody(a); }
__attribute__((target("avx2"))) void AddRowAvx2(const float* row, int W, float* col) {
  AddRowBody(row, W, col);
}
__attribute__((target("avx512f,avx512bw"))) void MaskRowAvx512(const RowArgs& a) {
  MaskRowBody(a);
}
__attribute__((target("avx512f,avx512bw"))) void AddRowAvx512(const float* row, int W,
                                                              float* col) {
  AddRowBody(row, W, col);
}
#endif

struct RowKernels {
  void (*mask)(const RowArgs&);
  void (*add)(const float*, int, float*);
};
RowKernels KernelsFor(SimdPath path) {
#if defined(PMVS_X86_KERNELS)
  if (path == SimdPath::kAvx512Bw || path == SimdPath::kAvx512Vnni) {
    return {&MaskRowAvx512, &AddRowAvx512};
  }
  if (path == SimdPath::kAvx2) return {&MaskRowAvx2, &AddRowAvx2};
#endif
  return {&MaskRowBase, &AddRowBase};
}

}  // namespace

GrayImage MaskDarkBackground(const GrayImage& image, double level) {
  return MaskDarkBackground(image, level, ActiveSimdPath());
}

GrayImage MaskDarkBackground(const GrayImage& image, double level, SimdPath path) {
  bool supported = false;
  for (SimdPath p : SupportedSimdPaths()) supported = supported || p == path;
  if (!supported) path = SimdPath::kScalar;  // the same image, on any CPU
  constexpr int r = 2;  // a 5 x 5 neighbourhood, clipped at the image border
  static_assert(r == 2, "the window sum below adds 2r + 1 = 5 terms");
  const int H = static_cast<int>(image.rows()), W = static_cast<int>(image.cols());
  GrayImage out(H, W);
  if (H == 0 || W == 0) return out;
  const RowKernels k = KernelsFor(path);
  // Per row: the column sums over rows y-r..y+r (padded with r zeros each side), then each window's
  // sum as 2r+1 shifted adds. No running sums, so no drift, and every loop vectorises. The window's
  // pixel count is rows(y) x cols(x).
  std::vector<float> padded(W + 2 * r, 0.0f), inv_cols(W);
  float* col = padded.data() + r;
  for (int x = 0; x < W; ++x) {
    inv_cols[x] = 1.0f / static_cast<float>(std::min(W - 1, x + r) - std::max(0, x - r) + 1);
  }
  const float inv_level = static_cast<float>(1.0 / level);
  for (int y = 0; y < H; ++y) {
    const int j0 = std::max(0, y - r), j1 = std::min(H - 1, y + r);
    std::copy_n(&image(j0, 0), W, col);
    for (int j = j0 + 1; j <= j1; ++j) k.add(&image(j, 0), W, col);
    const float inv_rows = 1.0f / static_cast<float>(j1 - j0 + 1);
    k.mask({padded.data(), &image(y, 0), inv_cols.data(), inv_rows, inv_level, W, &out(y, 0)});
  }
  return out;
}

}  // namespace pmvs
