// The PNG decoder (libpng) against OpenCV's imread, the decoder pmvs used before: every PNG colour
// type and bit depth (palette, tRNS, Adam7 interlace included), the shipped textures, corrupt or
// cut files, which both must refuse (ours with a one-line InputError naming the file) or both
// decode to the same pixels, and the PNGs pmvs writes. ReadGrayImage is held to OpenCV's samples
// put through the BT.601 formula pmvs applied to them (io/image_io.h); ReadTexturePng to
// imread(IMREAD_COLOR) byte for byte. JPEG and Netpbm: image_decode_jpeg_netpbm_test.cc.
#include "image_decode_support.h"

namespace pmvs::decode_test {
namespace {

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
}  // namespace pmvs::decode_test
