#include "core/dark_background.h"

#include <algorithm>
#include <vector>

namespace pmvs {

GrayImage MaskDarkBackground(const GrayImage& image, double level) {
  constexpr int r = 2;  // a 5 x 5 neighbourhood, clipped at the image border
  static_assert(r == 2, "the window sum below adds 2r + 1 = 5 terms");
  const int H = static_cast<int>(image.rows()), W = static_cast<int>(image.cols());
  GrayImage out(H, W);
  if (H == 0 || W == 0) return out;
  // Per row: the column sums over rows y-r..y+r (padded with r zeros each side), then each window's
  // sum as 2r+1 shifted adds. No running sums, so no drift, and every loop vectorises. The window's
  // pixel count is rows(y) x cols(x).
  std::vector<float> padded(W + 2 * r, 0.0f), inv_cols(W);
  float* __restrict col = padded.data() + r;
  for (int x = 0; x < W; ++x) {
    inv_cols[x] = 1.0f / static_cast<float>(std::min(W - 1, x + r) - std::max(0, x - r) + 1);
  }
  const float inv_level = static_cast<float>(1.0 / level);
  for (int y = 0; y < H; ++y) {
    const int j0 = std::max(0, y - r), j1 = std::min(H - 1, y + r);
    std::copy_n(&image(j0, 0), W, col);
    for (int j = j0 + 1; j <= j1; ++j) {
      const float* __restrict row = &image(j, 0);
      for (int x = 0; x < W; ++x) col[x] += row[x];
    }
    const float inv_rows = 1.0f / static_cast<float>(j1 - j0 + 1);
    const float* __restrict p = padded.data();
    const float* in = &image(y, 0);
    float* __restrict o = &out(y, 0);
    for (int x = 0; x < W; ++x) {
      const float sum = p[x] + p[x + 1] + p[x + 2] + p[x + 3] + p[x + 4];
      const float mean = sum * inv_rows * inv_cols[x];
      // w = clamp((mean - b) / b, 0, 1)
      const float w = std::clamp(mean * inv_level - 1.0f, 0.0f, 1.0f);
      o[x] = w * in[x];
    }
  }
  return out;
}

}  // namespace pmvs
