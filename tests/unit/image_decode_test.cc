// The image decoders (libpng, libjpeg, the hand-written Netpbm parser) against OpenCV's imread,
// the decoder pmvs used before: every PNG colour type and bit depth (palette, tRNS, Adam7
// interlace included), JPEG gray, colour and progressive, every Netpbm kind, and corrupt or cut
// files, which both must refuse (ours with a one-line InputError naming the file) or both decode
// to the same pixels. ReadGrayImage is held to OpenCV's samples put through the BT.601 formula
// pmvs applied to them (io/image_io.h); ReadTexturePng to imread(IMREAD_COLOR) byte for byte.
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

namespace pmvs {
namespace {

// Deterministic samples 0..max.
std::vector<unsigned> Samples(std::size_t n, unsigned max, unsigned seed) {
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

int SamplesPerPixel(int color_type) {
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
bool WritePngFile(const char* path, const PngSpec& spec, int w, int h, const unsigned* samples,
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
GrayImage GrayFromOpenCv(const std::string& path) {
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
template <typename F>
std::string ErrorOf(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// ReadGrayImage(path) equals OpenCV's reading bit for bit, or both refuse the file (not allowed
// when `valid`: then the comparison would hold nothing). Returns whether OpenCV decoded it.
bool ExpectGrayLikeOpenCv(const std::string& path, bool valid = false) {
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
void ExpectTextureLikeOpenCv(const std::string& path, bool valid = false) {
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

std::string ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void WriteBytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

constexpr int kW = 13, kH = 7;  // odd: partial bytes at 1/2/4 bits, every Adam7 pass uneven

const PngSpec kPngs[] = {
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
std::string MakePng(const std::string& dir, const PngSpec& spec, unsigned seed) {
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

TEST(ImageDecode, EveryPngKindLikeOpenCv) {
  const std::string dir = test::ScratchDir("decode_png");
  unsigned seed = 1;
  for (const PngSpec& spec : kPngs) {
    SCOPED_TRACE(spec.name);
    const std::string path = MakePng(dir, spec, seed++);
    ExpectGrayLikeOpenCv(path, true);
    ExpectTextureLikeOpenCv(path, true);
  }
}

TEST(ImageDecode, PngSamplesAgainstTheirWrittenValues) {
  // Independent of OpenCV: 8-bit gray reads back as written, 16-bit as value * 255 / 65535.
  const std::string dir = test::ScratchDir("decode_png_values");
  for (int depth : {8, 16}) {
    const PngSpec spec{depth == 8 ? "g8" : "g16", PNG_COLOR_TYPE_GRAY, depth, false, false};
    const unsigned max = (1u << depth) - 1;
    const std::vector<unsigned> s = Samples(kW * kH, max, 99);
    const std::string path = dir + "/" + spec.name + ".png";
    ASSERT_TRUE(WritePngFile(path.c_str(), spec, kW, kH, s.data(), nullptr, 0, nullptr, 0, nullptr));
    const GrayImage g = ReadGrayImage(path);
    for (int v = 0; v < kH; ++v)
      for (int u = 0; u < kW; ++u) {
        const float want = depth == 8 ? static_cast<float>(s[v * kW + u])
                                      : static_cast<float>(s[v * kW + u]) *
                                            static_cast<float>(255.0 / 65535.0);
        ASSERT_EQ(g(v, u), want) << depth << "-bit (" << u << "," << v << ")";
      }
  }
}

TEST(ImageDecode, ShippedTexturesLikeOpenCv) {
  for (const char* name : {"graffiti", "natural", "symmetric"}) {
    const std::string path = std::string(PMVS_TEST_SOURCE_DIR) + "/textures/" + name + ".png";
    ExpectGrayLikeOpenCv(path, true);
    ExpectTextureLikeOpenCv(path, true);
  }
}

TEST(ImageDecode, JpegLikeOpenCv) {
  const std::string dir = test::ScratchDir("decode_jpeg");
  cv::Mat color(37, 53, CV_8UC3), gray(37, 53, CV_8UC1);
  const std::vector<unsigned> s = Samples(37 * 53 * 3, 255, 5);
  for (int i = 0; i < 37 * 53 * 3; ++i) color.data[i] = static_cast<unsigned char>(s[i]);
  cv::GaussianBlur(color, color, cv::Size(5, 5), 1.5);  // some structure for the DCT
  cv::cvtColor(color, gray, cv::COLOR_BGR2GRAY);
  int n = 0;
  int decoded_cuts = 0;
  for (const cv::Mat* m : {&color, &gray}) {
    for (bool progressive : {false, true}) {
      const std::string path = dir + "/j" + std::to_string(n++) + ".jpg";
      ASSERT_TRUE(cv::imwrite(path, *m, {cv::IMWRITE_JPEG_QUALITY, 85,
                                         cv::IMWRITE_JPEG_PROGRESSIVE, progressive ? 1 : 0}));
      ExpectGrayLikeOpenCv(path, true);
      // Cut short, a JPEG may still decode (the missing rows filled in by libjpeg), as before.
      const std::string bytes = ReadBytes(path);
      for (std::size_t len : {bytes.size() * 3 / 4, bytes.size() / 3, std::size_t{200},
                              std::size_t{4}}) {
        const std::string cut = path + ".cut" + std::to_string(len) + ".jpg";
        WriteBytes(cut, bytes.substr(0, len));
        decoded_cuts += ExpectGrayLikeOpenCv(cut) ? 1 : 0;
      }
    }
  }
  EXPECT_GT(decoded_cuts, 0) << "no cut JPEG decoded: the comparison held nothing";
}

// The bytes of a literal, NULs included.
template <std::size_t N>
std::string Bin(const char (&s)[N]) {
  return std::string(s, N - 1);
}

TEST(ImageDecode, NetpbmLikeOpenCv) {
  const std::string dir = test::ScratchDir("decode_pnm");
  const std::vector<std::pair<std::string, std::string>> files = {
      {"p5_255", Bin("P5\n3 2\n255\n" "\x00\x10\x80\xff\x7f\x01")},
      {"p5_100", Bin("P5 3 2 100 " "\x00\x10\x64\xff\x32\x01")},  // not rescaled
      {"p5_comment", Bin("P5\n# a comment\n3 # more\n2\n255\n" "abcdef")},
      {"p5_16", Bin("P5\n2 2\n65535\n" "\x00\x00\xff\xff\x12\x34\x80\x00")},
      {"p5_1000", Bin("P5\n2 1\n1000\n" "\x03\xe8\x01\xf4")},
      {"p2_100", "P2\n3 2\n100\n0 50 100\n101 7 99\n"},  // scaled by 255/100, clamped
      {"p2_16", "P2\n2 1\n4095\n4095 17\n"},
      {"p3", "P3\n2 1\n255\n255 0 0  0 0 255\n"},
      {"p6", Bin("P6\n2 1\n255\n" "\xff\x00\x00\x10\x20\x30")},
      {"p6_16", Bin("P6\n1 1\n65535\n" "\xff\xff\x00\x00\x80\x00")},
      {"p1", "P1\n5 2\n1 0 1 0 1\n00110\n"},
      {"p4", Bin("P4\n10 2\n" "\xa5\xc0\x0f\xff")},
      // Refused by both:
      {"p5_short", Bin("P5\n4 4\n255\n" "abc")},
      {"p2_junk", "P2\n2 1\n255\n12 x\n"},
      {"p5_zero", "P5\n0 4\n255\n"},
      {"p5_maxval0", Bin("P5\n1 1\n0\n" "\x00")},
      {"p5_huge_maxval", Bin("P5\n1 1\n70000\n" "\x00\x00")},
      {"p7", "P7\n1 1\n255\n\x00"},
      {"p5_nospace", "P5"},
  };
  for (std::size_t i = 0; i < files.size(); ++i) {
    const auto& [name, bytes] = files[i];
    SCOPED_TRACE(name);
    const std::string path = dir + "/" + name + ".pgm";
    WriteBytes(path, bytes);
    ExpectGrayLikeOpenCv(path, i < 12);
    if (i >= 12) {
      EXPECT_NE(ErrorOf([&] { ReadGrayImage(path); }), "") << name;
    }
  }
}

TEST(ImageDecode, CorruptPngsRefusedOrDecodedLikeOpenCv) {
  const std::string dir = test::ScratchDir("decode_corrupt");
  const std::string good = MakePng(dir, kPngs[11], 3);  // rgb8
  const std::string bytes = ReadBytes(good);
  int n = 0;
  // Cut at every length: the signature, IHDR, inside IDAT, before IEND.
  for (std::size_t len = 0; len < bytes.size(); len += (len < 60 ? 1 : 7)) {
    const std::string path = dir + "/cut" + std::to_string(n++) + ".png";
    WriteBytes(path, bytes.substr(0, len));
    ExpectGrayLikeOpenCv(path);
    ExpectTextureLikeOpenCv(path);
  }
  // One byte changed, at a spread of offsets (CRC errors in IHDR and IDAT, bad zlib data).
  for (std::size_t at = 8; at < bytes.size(); at += 5) {
    std::string bad = bytes;
    bad[at] = static_cast<char>(bad[at] ^ 0x5a);
    const std::string path = dir + "/flip" + std::to_string(at) + ".png";
    WriteBytes(path, bad);
    ExpectGrayLikeOpenCv(path);
    ExpectTextureLikeOpenCv(path);
  }
  // A truncated file's error is one line naming it.
  const std::string cut = dir + "/cut_half.png";
  WriteBytes(cut, bytes.substr(0, bytes.size() / 2));
  const std::string msg = ErrorOf([&] { ReadGrayImage(cut); });
  EXPECT_EQ(msg.rfind(cut + ": cannot decode image", 0), 0u) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
}

TEST(ImageDecode, WrittenPngsReadBackByOpenCv) {
  // The encoder against an independent decoder: OpenCV reads the same pixels back.
  const std::string dir = test::ScratchDir("decode_write");
  Gray8Image g(kH, kW);
  const std::vector<unsigned> s = Samples(kW * kH * 3, 255, 11);
  for (int i = 0; i < kW * kH; ++i) g.data()[i] = static_cast<std::uint8_t>(s[i]);
  WritePng(dir + "/g.png", g);
  cv::Mat mg = cv::imread(dir + "/g.png", cv::IMREAD_UNCHANGED);
  ASSERT_EQ(mg.type(), CV_8UC1);
  ASSERT_EQ(mg.rows, kH);
  ASSERT_EQ(mg.cols, kW);
  for (int v = 0; v < kH; ++v)
    for (int u = 0; u < kW; ++u) EXPECT_EQ(mg.at<unsigned char>(v, u), g(v, u));
  RgbImage rgb;
  rgb.width = kW;
  rgb.height = kH;
  rgb.data.resize(3 * kW * kH);
  for (int i = 0; i < 3 * kW * kH; ++i) rgb.data[i] = static_cast<std::uint8_t>(s[i]);
  WritePng(dir + "/c.png", rgb);
  cv::Mat mc = cv::imread(dir + "/c.png", cv::IMREAD_UNCHANGED);
  ASSERT_EQ(mc.type(), CV_8UC3);
  for (int v = 0; v < kH; ++v)
    for (int u = 0; u < kW; ++u)
      for (int c = 0; c < 3; ++c)
        EXPECT_EQ(mc.ptr<unsigned char>(v)[3 * u + 2 - c], rgb.pixel(u, v)[c]);
}

}  // namespace
}  // namespace pmvs
