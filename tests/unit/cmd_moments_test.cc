// `pmvs moments` through the real binary: the JSON against the closed form of a Gaussian blob and
// the conventions of the README (I/255, dA = 1/(fx fy)), and the exit code of bad input.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "io/image_io.h"
#include "test_support.h"

namespace pmvs {
namespace {

int RunCapture(const std::string& args, std::string* out) {
  const std::string dir = test::ScratchDir("cli");
  const std::string cmd = test::PmvsBinary() + " " + args + " > " + dir + "/out 2> " + dir + "/err";
  const int rc = std::system(cmd.c_str());
  std::ifstream f(dir + "/out"), e(dir + "/err");
  std::stringstream so, se;
  so << f.rdbuf();  // an empty file sets failbit on the stream it is inserted into: use two
  se << e.rdbuf();
  *out = so.str() + se.str();
  return WEXITSTATUS(rc);
}

TEST(CmdMomentsTest, GaussianBlobJsonMatchesClosedForm) {
  const std::string dir = test::ScratchDir("blob");
  GrayImage img(240, 320);
  const double u0 = 150.2, v0 = 110.6, s = 12;
  for (int v = 0; v < 240; ++v)
    for (int u = 0; u < 320; ++u)
      img(v, u) = static_cast<float>(
          std::round(250.0 * std::exp(-0.5 * (std::pow((u - u0) / s, 2) + std::pow((v - v0) / s, 2)))));
  WritePng(dir + "/blob.png", img);
  std::string out;
  ASSERT_EQ(RunCapture("moments " + dir + "/blob.png --fx 300 --fy 300 --cx 159.5 --cy 119.5 "
                       "--zstar 0.8 --order 4",
                       &out),
            0)
      << out;
  const nlohmann::json j = nlohmann::json::parse(out);
  // m00 = (250/255) 2 pi sigma^2 / (fx fy). Rounding to 8 bits zeroes the tail where the blob is
  // below 0.5 gray levels (r > 3.5 sigma), which holds exp(-3.5^2/2) = 0.2 % of the mass, and
  // 0.9 % of the second moment: the tolerances are set by that.
  const double sig = s / 300.0;
  EXPECT_NEAR(j["moments"]["00"].get<double>() / (250.0 / 255 * 2 * M_PI * sig * sig), 1, 3e-3);
  EXPECT_NEAR(j["moments"]["10"].get<double>() / j["moments"]["00"].get<double>(),
              (u0 - 159.5) / 300, 1e-4);
  EXPECT_NEAR(j["features"]["an"].get<double>(), 0.8, 1e-12);  // no --desired: an = Z*
  EXPECT_NEAR(j["centered"]["20"].get<double>() / j["moments"]["00"].get<double>(), sig * sig,
              1.5e-2 * sig * sig);
  ASSERT_EQ(j["interaction"].size(), 6u);
  // Parallel plane, a* = a: the translation block of (xn, yn, an) is -identity.
  EXPECT_NEAR(j["interaction"][0][0].get<double>(), -1, 1e-12);
  EXPECT_NEAR(j["interaction"][2][2].get<double>(), -1, 1e-12);
  EXPECT_TRUE(j["moments"].contains("04"));
}

TEST(CmdMomentsTest, BadInputIsExitCodeTwoWithOneLine) {
  std::string out;
  EXPECT_EQ(RunCapture("moments /nonexistent.png --fx 1 --fy 1 --cx 0 --cy 0", &out), 2);
  EXPECT_NE(out.find("/nonexistent.png"), std::string::npos) << out;
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
  const std::string dir = test::ScratchDir("black");
  WritePng(dir + "/black.png", GrayImage(GrayImage::Zero(20, 30)));
  EXPECT_EQ(RunCapture("moments " + dir + "/black.png --fx 10 --fy 10 --cx 15 --cy 10", &out), 2);
  EXPECT_NE(out.find("zero intensity"), std::string::npos) << out;
  EXPECT_EQ(RunCapture("moments " + dir + "/black.png --fx -10 --fy 10 --cx 15 --cy 10", &out), 2);
  EXPECT_NE(out.find("fx"), std::string::npos) << out;
}

}  // namespace
}  // namespace pmvs
