// The JPEG (libjpeg) and Netpbm decoders against OpenCV's imread: JPEG gray, colour and
// progressive, every Netpbm kind, and corrupt or cut files, which both must refuse (ours with a
// one-line InputError naming the file) or both decode to the same pixels
// (tests/support/image_decode_support.h).
#include "image_decode_support.h"

namespace pmvs::decode_test {
namespace {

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


}  // namespace
}  // namespace pmvs::decode_test
