#include "core/dark_background.h"

#include <algorithm>
#include <vector>

namespace pmvs {

GrayImage MaskDarkBackground(const GrayImage& image, double level) {
  constexpr int r = 2;  // a 5 x 5 neighbourhood, clipped at the image border
  const int H = static_cast<int>(image.rows()), W = static_cast<int>(image.cols());
  // Column sums over rows y-r..y+r, slid down the image; then a running sum along each row.
  std::vector<double> col(W, 0.0);
  for (int y = 0; y < std::min(r, H); ++y)
    for (int x = 0; x < W; ++x) col[x] += image(y, x);
  GrayImage out(H, W);
  const double thr = level;
  for (int y = 0; y < H; ++y) {
    if (y + r < H)
      for (int x = 0; x < W; ++x) col[x] += image(y + r, x);
    if (y - r - 1 >= 0)
      for (int x = 0; x < W; ++x) col[x] -= image(y - r - 1, x);
    const int rows = std::min(H - 1, y + r) - std::max(0, y - r) + 1;
    double row = 0;
    for (int x = 0; x < std::min(r, W); ++x) row += col[x];
    for (int x = 0; x < W; ++x) {
      if (x + r < W) row += col[x + r];
      if (x - r - 1 >= 0) row -= col[x - r - 1];
      const int cols = std::min(W - 1, x + r) - std::max(0, x - r) + 1;
      const double mean = row / (rows * cols);
      const double w = std::clamp((mean - thr) / thr, 0.0, 1.0);
      out(y, x) = static_cast<float>(w * image(y, x));
    }
  }
  return out;
}

}  // namespace pmvs
