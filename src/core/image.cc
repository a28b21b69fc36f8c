#include "core/image.h"

namespace pmvs {

GrayImage RgbToGray(const RgbImage& rgb) {
  GrayImage g(rgb.height, rgb.width);
  for (int v = 0; v < rgb.height; ++v) {
    for (int u = 0; u < rgb.width; ++u) {
      const std::uint8_t* p = rgb.pixel(u, v);
      g(v, u) = 0.299f * p[0] + 0.587f * p[1] + 0.114f * p[2];
    }
  }
  return g;
}

}  // namespace pmvs
