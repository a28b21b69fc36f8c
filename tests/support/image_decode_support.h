// What the image-decoder tests share (tests/unit/image_decode_test.cc, PNG;
// tests/unit/image_decode_jpeg_netpbm_test.cc, JPEG and Netpbm): deterministic samples, PNGs of
// every colour type and bit depth written with libpng, and the comparisons with OpenCV's imread,
// the decoder pmvs used before.
#pragma once
#include <gtest/gtest.h>
#include <png.h>

#include <csetjmp>
#include <cstdint>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/image.h"
#include "io/image_io.h"
#include "test_support.h"
#include "error_of.h"

namespace pmvs::decode_test {

// Deterministic samples 0..max.
inline std::vector<unsigned> Samples(std::size_t n, unsigned max, unsigned seed) {
  std::vector<unsigned> s(n);
  std::uint32_t x = seed * 2654435761u + 12345u;
  for (auto& v : s) {
    x = x * 1664525u + 1013904223u;
    v = (x >> 8) % (max + 1);
  }
  // The extremes are always there.
  if (n >= 2) {
    s[0] = 0;
    s[1] = max;
  }
  return s;
}

struct PngSpec {
  const char* name;
  int color_type;
  int bit_depth;
  bool interlace;
  bool trns;
};

inline int SamplesPerPixel(int color_type) {
  switch (color_type) {
    case PNG_COLOR_TYPE_GRAY: return 1;
    case PNG_COLOR_TYPE_GRAY_ALPHA: return 2;
    case PNG_COLOR_TYPE_RGB: return 3;
    case PNG_COLOR_TYPE_RGB_ALPHA: return 4;
    default: return 1;  // palette index
  }
}

// Packs samples into PNG rows (big-endian 16-bit, MSB-first sub-byte) and writes them with
// libpng's writer. C-style: nothing with a destructor lives across the setjmp.
inline bool WritePngFile(const char* path, const PngSpec& spec, int w, int h, const unsigned* samples,
                  const png_color* palette, int palette_size, const png_byte* trans, int num_trans,
                  const png_color_16* trans_color) {
  FILE* f = std::fopen(path, "wb");
  if (f == nullptr) return false;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  const int spp = SamplesPerPixel(spec.color_type);
  const std::size_t rowbytes = (static_cast<std::size_t>(w) * spp * spec.bit_depth + 7) / 8;
  unsigned char* volatile buf = static_cast<unsigned char*>(std::calloc(rowbytes * h, 1));
  if (setjmp(png_jmpbuf(png))) {
    std::free(buf);
    png_destroy_write_struct(&png, &info);
    std::fclose(f);
    return false;
  }
  for (int y = 0; y < h; ++y) {
    unsigned char* row = buf + y * rowbytes;
    for (int i = 0; i < w * spp; ++i) {
      const unsigned v = samples[y * w * spp + i];
      if (spec.bit_depth == 16) {
        row[2 * i] = static_cast<unsigned char>(v >> 8);
        row[2 * i + 1] = static_cast<unsigned char>(v & 0xff);
      } else if (spec.bit_depth == 8) {
        row[i] = static_cast<unsigned char>(v);
      } else {
        const int bit = i * spec.bit_depth;
        row[bit / 8] |= static_cast<unsigned char>(v << (8 - spec.bit_depth - bit % 8));
      }
    }
  }
  png_init_io(png, f);
  png_set_IHDR(png, info, w, h, spec.bit_depth, spec.color_type,
               spec.interlace ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (spec.color_type == PNG_COLOR_TYPE_PALETTE) png_set_PLTE(png, info, palette, palette_size);
  if (spec.trns) png_set_tRNS(png, info, trans, num_trans, trans_color);
  png_write_info(png, info);
  png_bytep* rows = static_cast<png_bytep*>(std::malloc(sizeof(png_bytep) * h));
  for (int y = 0; y < h; ++y) rows[y] = buf + y * rowbytes;
  png_write_image(png, rows);
  png_write_end(png, info);
  std::free(rows);
  std::free(buf);
  png_destroy_write_struct(&png, &info);
  std::fclose(f);
  return true;
}

// What ReadGrayImage must return: OpenCV's samples through the formula pmvs applied to them.
inline GrayImage GrayFromOpenCv(const std::string& path) {
  cv::Mat m = cv::imread(path, cv::IMREAD_UNCHANGED);
  if (m.empty()) return GrayImage();
  const double scale = m.depth() == CV_16U ? 255.0 / 65535.0 : 1.0;
  cv::Mat f;
  m.convertTo(f, CV_32F, scale);
  const int ch = f.channels();
  GrayImage out(f.rows, f.cols);
  for (int v = 0; v < f.rows; ++v) {
    const float* row = f.ptr<float>(v);
    for (int u = 0; u < f.cols; ++u) {
      const float* p = row + u * ch;  // B, G, R (, A)
      out(v, u) = ch >= 3 ? 0.114f * p[0] + 0.587f * p[1] + 0.299f * p[2] : p[0];
    }
  }
  return out;
}

// The one-line InputError of ReadGrayImage / ReadTexturePng, or "" when it returns.
using test::ErrorOf;

// ReadGrayImage(path) equals OpenCV's reading bit for bit, or both refuse the file (not allowed
// when `valid`: then the comparison would hold nothing). Returns whether OpenCV decoded it.
inline bool ExpectGrayLikeOpenCv(const std::string& path, bool valid = false) {
  const GrayImage want = GrayFromOpenCv(path);
  if (want.size() == 0) {
    EXPECT_FALSE(valid) << "OpenCV refused a valid file: " << path;
    const std::string msg = ErrorOf([&] { ReadGrayImage(path); });
    EXPECT_NE(msg.find(path + ": "), std::string::npos) << "decoded what OpenCV refused: " << path;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    return false;
  }
  GrayImage got;
  const std::string msg = ErrorOf([&] { got = ReadGrayImage(path); });
  EXPECT_EQ(msg, "") << "refused what OpenCV decoded";
  EXPECT_EQ(got.rows(), want.rows()) << path;
  EXPECT_EQ(got.cols(), want.cols()) << path;
  if (got.rows() != want.rows() || got.cols() != want.cols()) return true;
  int differ = 0;
  for (int v = 0; v < want.rows(); ++v)
    for (int u = 0; u < want.cols(); ++u)
      if (!(got(v, u) == want(v, u))) {  // bit-exact (no NaN can occur)
        if (differ++ < 3) ADD_FAILURE() << path << " (" << u << "," << v << "): " << got(v, u)
                                        << " vs OpenCV " << want(v, u);
      }
  EXPECT_EQ(differ, 0) << path;
  return true;
}

// ReadTexturePng(path) equals imread(IMREAD_COLOR) byte for byte, or both refuse the file.
inline void ExpectTextureLikeOpenCv(const std::string& path, bool valid = false) {
  cv::Mat bgr = cv::imread(path, cv::IMREAD_COLOR);
  if (bgr.empty()) {
    EXPECT_FALSE(valid) << "OpenCV refused a valid file: " << path;
    const std::string msg = ErrorOf([&] { ReadTexturePng(path); });
    EXPECT_NE(msg.find(path + ": "), std::string::npos) << "decoded what OpenCV refused: " << path;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    return;
  }
  RgbImage got;
  const std::string msg = ErrorOf([&] { got = ReadTexturePng(path); });
  ASSERT_EQ(msg, "") << "refused what OpenCV decoded";
  ASSERT_EQ(got.width, bgr.cols);
  ASSERT_EQ(got.height, bgr.rows);
  int differ = 0;
  for (int v = 0; v < bgr.rows; ++v)
    for (int u = 0; u < bgr.cols; ++u)
      for (int c = 0; c < 3; ++c)
        if (got.pixel(u, v)[c] != bgr.ptr<unsigned char>(v)[3 * u + 2 - c]) ++differ;
  EXPECT_EQ(differ, 0) << path;
}

inline std::string ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

inline void WriteBytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

constexpr int kW = 13, kH = 7;  // odd: partial bytes at 1/2/4 bits, every Adam7 pass uneven

inline const PngSpec kPngs[] = {
    {"gray1", PNG_COLOR_TYPE_GRAY, 1, false, false},
    {"gray2", PNG_COLOR_TYPE_GRAY, 2, false, false},
    {"gray4", PNG_COLOR_TYPE_GRAY, 4, false, false},
    {"gray8", PNG_COLOR_TYPE_GRAY, 8, false, false},
    {"gray16", PNG_COLOR_TYPE_GRAY, 16, false, false},
    {"gray8_trns", PNG_COLOR_TYPE_GRAY, 8, false, true},
    {"gray16_trns", PNG_COLOR_TYPE_GRAY, 16, false, true},
    {"gray8_adam7", PNG_COLOR_TYPE_GRAY, 8, true, false},
    {"gray2_adam7", PNG_COLOR_TYPE_GRAY, 2, true, false},
    {"ga8", PNG_COLOR_TYPE_GRAY_ALPHA, 8, false, false},
    {"ga16", PNG_COLOR_TYPE_GRAY_ALPHA, 16, false, false},
    {"rgb8", PNG_COLOR_TYPE_RGB, 8, false, false},
    {"rgb16", PNG_COLOR_TYPE_RGB, 16, false, false},
    {"rgb8_trns", PNG_COLOR_TYPE_RGB, 8, false, true},
    {"rgb16_trns", PNG_COLOR_TYPE_RGB, 16, false, true},
    {"rgb8_adam7", PNG_COLOR_TYPE_RGB, 8, true, false},
    {"rgba8", PNG_COLOR_TYPE_RGB_ALPHA, 8, false, false},
    {"rgba16", PNG_COLOR_TYPE_RGB_ALPHA, 16, false, false},
    {"rgba16_adam7", PNG_COLOR_TYPE_RGB_ALPHA, 16, true, false},
    {"pal1", PNG_COLOR_TYPE_PALETTE, 1, false, false},
    {"pal2", PNG_COLOR_TYPE_PALETTE, 2, false, false},
    {"pal4", PNG_COLOR_TYPE_PALETTE, 4, false, false},
    {"pal8", PNG_COLOR_TYPE_PALETTE, 8, false, false},
    {"pal8_trns", PNG_COLOR_TYPE_PALETTE, 8, false, true},
    {"pal4_trns_adam7", PNG_COLOR_TYPE_PALETTE, 4, true, true},
};

// Writes kPngs[i] into dir; returns its path.
inline std::string MakePng(const std::string& dir, const PngSpec& spec, unsigned seed) {
  const std::string path = dir + "/" + spec.name + ".png";
  const bool pal = spec.color_type == PNG_COLOR_TYPE_PALETTE;
  const int spp = SamplesPerPixel(spec.color_type);
  const unsigned max = (1u << spec.bit_depth) - 1;
  const std::vector<unsigned> s = Samples(static_cast<std::size_t>(kW) * kH * spp, max, seed);
  png_color palette[256];
  const std::vector<unsigned> pc = Samples(3 * 256, 255, seed + 7);
  for (int i = 0; i < 256; ++i)
    palette[i] = {static_cast<png_byte>(pc[3 * i]), static_cast<png_byte>(pc[3 * i + 1]),
                  static_cast<png_byte>(pc[3 * i + 2])};
  png_byte trans[256];
  for (int i = 0; i < 256; ++i) trans[i] = static_cast<png_byte>((i * 37) & 0xff);
  png_color_16 tc{};
  tc.gray = static_cast<png_uint_16>(s[2 % s.size()]);
  tc.red = static_cast<png_uint_16>(s[0]);
  tc.green = static_cast<png_uint_16>(s[1 % s.size()]);
  tc.blue = static_cast<png_uint_16>(s[2 % s.size()]);
  const int palette_size = pal ? static_cast<int>(max + 1) : 0;
  EXPECT_TRUE(WritePngFile(path.c_str(), spec, kW, kH, s.data(), palette, palette_size, trans,
                           pal ? palette_size / 2 + 1 : 1, &tc))
      << path;
  return path;
}

}  // namespace pmvs::decode_test
