// Pixels as a decoder hands them over, before they become a GrayImage or an RgbImage.
#pragma once
#include <cstdint>
#include <cstring>
#include <vector>

namespace pmvs {

// Interleaved samples, row 0 at the top: 1 channel (gray), 3 (R, G, B) or 4 (R, G, B, A).
// depth 8: one byte per sample; depth 16: one native-endian std::uint16_t per sample.
struct DecodedImage {
  int width = 0;
  int height = 0;
  int channels = 0;
  int depth = 8;
  std::vector<std::uint8_t> bytes;

  // Sample c of pixel (u, v), as stored (0..255 or 0..65535).
  unsigned Sample(int u, int v, int c) const {
    const std::size_t i = (static_cast<std::size_t>(v) * width + u) * channels + c;
    if (depth == 8) return bytes[i];
    std::uint16_t s;
    std::memcpy(&s, bytes.data() + 2 * i, 2);
    return s;
  }
};

// The decoders' size limits, OpenCV's imread limits (CV_IO_MAX_IMAGE_WIDTH, _HEIGHT, _PIXELS), so
// that a file OpenCV refused as too large is refused here too.
constexpr long kMaxImageSide = 1L << 20;
constexpr long long kMaxImagePixels = 1LL << 30;
inline bool ImageSizeOk(long width, long height) {
  return width > 0 && height > 0 && width <= kMaxImageSide && height <= kMaxImageSide &&
         static_cast<long long>(width) * height <= kMaxImagePixels;
}

}  // namespace pmvs
