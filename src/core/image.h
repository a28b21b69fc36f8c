// Gray and colour images. Row-major, row 0 at the top (image v axis points down), pixel centres at
// integer (u, v): u is the column, v the row.
#pragma once
#include <cstdint>
#include <Eigen/Core>

namespace pmvs {

// Gray image of floats, values in whatever scale the producer states (0..255 from renderers).
using GrayImage = Eigen::Array<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
// Metric depth along the optical axis (z in the CV camera frame), metres, row 0 at the top.
using DepthImage = GrayImage;
// 8-bit gray image.
using Gray8Image = Eigen::Array<std::uint8_t, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
// 8-bit gray pixels owned by someone else (a numpy array: python/py_common.h), read in place.
using Gray8View = Eigen::Map<const Gray8Image>;

// Packed 8-bit RGB, row 0 at the top.
struct RgbImage {
  int width = 0;
  int height = 0;
  Eigen::Array<std::uint8_t, Eigen::Dynamic, 1> data;  // 3 * width * height bytes
  std::uint8_t* pixel(int u, int v) { return data.data() + 3 * (v * width + u); }
  const std::uint8_t* pixel(int u, int v) const { return data.data() + 3 * (v * width + u); }
};

// ITU-R BT.601 luma, the formula OpenCV's cvtColor(RGB2GRAY) uses: Y = 0.299 R + 0.587 G + 0.114 B.
GrayImage RgbToGray(const RgbImage& rgb);

}  // namespace pmvs
