// The io layer: atomic writes leave no temporary files, bad folders fail up front, CSV rows are
// whole and deterministic, and bad images are InputErrors naming the file.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>

#include "core/error.h"
#include "core/image.h"
#include "io/atomic_file.h"
#include "io/csv_log.h"
#include "io/image_io.h"
#include "io/summary_json.h"
#include "io/versions.h"
#include "error_of.h"
#include "test_support.h"

namespace pmvs {
namespace {

namespace fs = std::filesystem;

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

using test::ErrorOf;  // the InputError message of f(), or ""

int FileCount(const std::string& dir) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) n += e.is_regular_file();
  return n;
}

TEST(IoTest, AtomicWriteReplacesAndLeavesNoTemp) {
  const std::string dir = test::ScratchDir("io_atomic");
  const std::string path = dir + "/a.txt";
  WriteFileAtomic(path, "first");
  WriteFileAtomic(path, std::string("second\0bytes", 12));
  EXPECT_EQ(ReadText(path), std::string("second\0bytes", 12));
  EXPECT_EQ(FileCount(dir), 1);
}

TEST(IoTest, AtomicWriteIntoMissingFolderFails) {
  std::string msg = ErrorOf([] { WriteFileAtomic("/nonexistent_pmvs_dir/a.txt", "x"); });
  EXPECT_NE(msg.find("/nonexistent_pmvs_dir/a.txt"), std::string::npos) << msg;
}

TEST(IoTest, CheckWritableDir) {
  const std::string dir = test::ScratchDir("io_dir") + "/runs/deep/er";
  CheckWritableDir(dir);  // creates it
  EXPECT_TRUE(fs::is_directory(dir));
  EXPECT_EQ(FileCount(dir), 0);  // the probe file is gone
  // Tests run as root, which may write anywhere: a path under a regular file cannot be a folder.
  const std::string file = test::ScratchDir("io_file") + "/plain";
  std::ofstream(file) << "x";
  std::string msg = ErrorOf([&] { CheckWritableDir(file + "/sub"); });
  EXPECT_NE(msg.find(file + "/sub"), std::string::npos) << msg;
  msg = ErrorOf([&] { CheckWritableDir(file); });
  EXPECT_NE(msg.find(file + ": "), std::string::npos) << msg;
}

TEST(IoTest, CsvRows) {
  const std::string path = test::ScratchDir("io_csv") + "/log.csv";
  {
    CsvLog log(path, {{"iter"}, {"t"}, {"s", 3}, {"status"}});
    EXPECT_EQ(log.header().size(), 6u);
    log.Add(0).Add(0.1).Add(Eigen::Vector3d(1.0, -2.5, 1e-17)).Add("ok").EndRow();
    // Every row is on disk as soon as it ends, before Close.
    EXPECT_EQ(ReadText(path), "iter,t,s_0,s_1,s_2,status\n0,0.1,1,-2.5,1e-17,ok\n");
    log.Add(1)
        .Add(std::numeric_limits<double>::quiet_NaN())
        .Add(Eigen::Vector3d(0, 0, 0))
        .Add("lost, \"badly\"")
        .EndRow();
    EXPECT_EQ(log.rows(), 2);
    log.Add(2);
    EXPECT_THROW(log.EndRow(), std::logic_error);  // too few cells: nothing written
    log.Close();
  }
  EXPECT_EQ(
      ReadText(path),
      "iter,t,s_0,s_1,s_2,status\n0,0.1,1,-2.5,1e-17,ok\n1,nan,0,0,0,\"lost, \"\"badly\"\"\"\n");
}

TEST(IoTest, CsvNumbersRoundTrip) {
  const std::string path = test::ScratchDir("io_csv_rt") + "/log.csv";
  const double x = 0.1 + 0.2;
  {
    CsvLog log(path, {{"x"}});
    log.Add(x).EndRow();
  }
  std::string text = ReadText(path);
  EXPECT_EQ(std::stod(text.substr(text.find('\n') + 1)), x);
}

TEST(IoTest, CsvUnwritableIsInputError) {
  std::string msg = ErrorOf([] { CsvLog log("/nonexistent_pmvs_dir/log.csv", {{"x"}}); });
  EXPECT_NE(msg.find("/nonexistent_pmvs_dir/log.csv"), std::string::npos) << msg;
}

TEST(IoTest, PngRoundTrip) {
  const std::string dir = test::ScratchDir("io_png");
  GrayImage g(3, 4);
  g << 0, 10, 20, 30, 40, 50, 60, 70, 80, 90, 255, 300;  // 300 clamps to 255
  WritePng(dir + "/g.png", g);
  GrayImage back = ReadGrayImage(dir + "/g.png");
  ASSERT_EQ(back.rows(), 3);
  ASSERT_EQ(back.cols(), 4);
  EXPECT_FLOAT_EQ(back(0, 1), 10);
  EXPECT_FLOAT_EQ(back(2, 3), 255);

  RgbImage rgb;
  rgb.width = 2;
  rgb.height = 1;
  rgb.data.resize(6);
  rgb.data << 255, 0, 0, 0, 0, 255;  // red, blue
  WritePng(dir + "/c.png", rgb);
  GrayImage y = ReadGrayImage(dir + "/c.png");
  EXPECT_NEAR(y(0, 0), 0.299f * 255, 1e-3);  // BT.601
  EXPECT_NEAR(y(0, 1), 0.114f * 255, 1e-3);
  RgbImage t = ReadTexturePng(dir + "/c.png");
  EXPECT_EQ(t.width, 2);
  EXPECT_EQ(t.pixel(0, 0)[0], 255);
  EXPECT_EQ(t.pixel(1, 0)[2], 255);
  EXPECT_EQ(FileCount(dir), 2);
}

TEST(IoTest, ImageReadErrorsNameTheFile) {
  const std::string dir = test::ScratchDir("io_bad");
  std::string missing = dir + "/missing.png";
  std::string msg = ErrorOf([&] { ReadGrayImage(missing); });
  EXPECT_NE(msg.find(missing), std::string::npos) << msg;

  // A PNG cut short: the signature is right, the data are not all there.
  GrayImage g = GrayImage::Constant(64, 64, 128.0f);
  for (int v = 0; v < 64; ++v) g(v, v) = 0;
  WritePng(dir + "/good.png", g);
  std::string bytes = ReadText(dir + "/good.png");
  std::string truncated = dir + "/truncated.png";
  std::ofstream(truncated, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  msg = ErrorOf([&] { ReadGrayImage(truncated); });
  EXPECT_NE(msg.find(truncated), std::string::npos) << msg;

  std::string junk = dir + "/junk.png";
  std::ofstream(junk, std::ios::binary) << "this is not an image";
  msg = ErrorOf([&] { ReadGrayImage(junk); });
  EXPECT_NE(msg.find(junk), std::string::npos) << msg;
  msg = ErrorOf([&] { ReadTexturePng(junk); });
  EXPECT_NE(msg.find(junk + ": texture is not a PNG"), std::string::npos) << msg;

  // A valid image that is not a PNG is still not a texture.
  std::string pgm = dir + "/image.pgm";
  std::ofstream(pgm, std::ios::binary) << "P5\n2 1\n255\n" << '\x10' << '\x20';
  EXPECT_FLOAT_EQ(ReadGrayImage(pgm)(0, 1), 32);
  msg = ErrorOf([&] { ReadTexturePng(pgm); });
  EXPECT_NE(msg.find(pgm), std::string::npos) << msg;
  msg = ErrorOf([&] { ReadTexturePng(dir + "/none.png"); });
  EXPECT_NE(msg.find(dir + "/none.png"), std::string::npos) << msg;
}

TEST(IoTest, SixteenBitImagesScaleTo255) {
  const std::string pgm = test::ScratchDir("io_16") + "/deep.pgm";
  std::ofstream(pgm, std::ios::binary) << "P5\n2 1\n65535\n"
                                       << '\xff' << '\xff' << '\x00' << '\x00';
  GrayImage g = ReadGrayImage(pgm);
  EXPECT_FLOAT_EQ(g(0, 0), 255);
  EXPECT_FLOAT_EQ(g(0, 1), 0);
}

TEST(IoTest, JsonNonFiniteIsNull) {
  const std::string path = test::ScratchDir("io_json") + "/summary.json";
  nlohmann::json j = {{"a", 1.5}, {"b", std::nan("")}, {"c", HUGE_VAL}};
  WriteJsonAtomic(path, j);
  nlohmann::json back = nlohmann::json::parse(ReadText(path));
  EXPECT_EQ(back["a"], 1.5);
  EXPECT_TRUE(back["b"].is_null());
  EXPECT_TRUE(back["c"].is_null());
  EXPECT_EQ(ReadText(path).back(), '\n');
}

TEST(IoTest, VersionsNameTheLibraries) {
  nlohmann::json v = SoftwareVersions();
  for (const char* key : {"pmvs", "mujoco", "eigen", "libpng", "libjpeg", "yaml_cpp", "compiler"}) {
    EXPECT_TRUE(v.contains(key)) << key;
  }
  EXPECT_FALSE(v["mujoco"].get<std::string>().empty());
}

}  // namespace
}  // namespace pmvs
