// The moment kernels of every instruction set this CPU runs (core/simd_dispatch.h) against the
// scalar set, bit for bit: the shipped textures and rendered-like random images, 8-bit and float,
// odd sizes, ROIs, every order up to 5 (and the largest, 12); the dark-background mask's loops
// (core/dark_background.cc) likewise. The scalar set itself against a
// plain double sum of eq. (1). Then PMVS_SIMD through the real binary: a forced scalar run of
// `pmvs moments` prints the same JSON as the default, a bad value is a one-line error, exit 2,
// and `pmvs --version` names the kernels.
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "core/dark_background.h"
#include "core/image.h"
#include "moments/moments.h"
#include "core/simd_dispatch.h"
#include "test_support.h"

namespace pmvs {
namespace {

Intrinsics K(int w, int h) { return {0.9 * w + 3.1, 0.9 * w + 2.7, 0.5 * w - 0.3, 0.5 * h + 0.2}; }

// Smooth blobs with noise on a black border, as the renders are; every byte value occurs.
Gray8Image RenderLike(int h, int w, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(0, 1);
  Gray8Image g(h, w);
  const double bu = U(rng) * w, bv = U(rng) * h, s = 0.2 * (w + h) + 1;
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const double d2 = (u - bu) * (u - bu) + (v - bv) * (v - bv);
      g(v, u) = static_cast<std::uint8_t>(std::min(255.0, 255 * std::exp(-d2 / (s * s)) + 40 * U(rng)));
    }
  g(0, 0) = 255;  // the largest value, where A_l is largest (the int32 bound of moments.cc)
  return g;
}

std::vector<Gray8Image> TestImages() {
  std::vector<Gray8Image> out;
  for (const char* t : {"natural", "graffiti", "symmetric"}) {
    const cv::Mat m = cv::imread(test::SourcePath("textures/" + std::string(t) + ".png"),
                                 cv::IMREAD_GRAYSCALE);
    EXPECT_FALSE(m.empty()) << t;
    if (m.empty()) continue;
    Gray8Image g(m.rows, m.cols);
    for (int v = 0; v < m.rows; ++v)
      for (int u = 0; u < m.cols; ++u) g(v, u) = m.at<std::uint8_t>(v, u);
    out.push_back(g);
  }
  // Widths around the kernels' steps (4, 8, 16, 32 columns) and heights around the 16-row tile.
  const int sizes[][2] = {{480, 640}, {1, 1}, {17, 7}, {33, 31}, {15, 33}, {16, 63}, {31, 65},
                          {37, 101}, {2, 129}, {50, 96}};
  unsigned seed = 1;
  for (const auto& s : sizes) out.push_back(RenderLike(s[0], s[1], seed++));
  Gray8Image saturated = Gray8Image::Constant(40, 70, 255);
  out.push_back(saturated);
  return out;
}

std::vector<Roi> Rois(const Gray8Image& g) {
  const int w = static_cast<int>(g.cols()), h = static_cast<int>(g.rows());
  std::vector<Roi> r = {Roi{}};
  if (w > 4 && h > 4) r.push_back({1, 2, w - 1, h - 1});
  if (w > 40 && h > 20) r.push_back({3, 5, 3 + 37, 5 + 13});
  return r;
}

// Exact equality, entry by entry.
void ExpectSame(const Moments& a, const Moments& b, const std::string& what) {
  ASSERT_EQ(a.order(), b.order()) << what;
  for (int p = 0; p <= a.order(); ++p)
    for (int q = 0; p + q <= a.order(); ++q) {
      ASSERT_EQ(a(p, q), b(p, q)) << what << " m" << p << q;
    }
}

TEST(MomentsSimd, ScalarIsTheFirstPathAndTheActiveOneIsSupported) {
  const std::vector<SimdPath> paths = SupportedSimdPaths();
  ASSERT_FALSE(paths.empty());
  EXPECT_EQ(paths.front(), SimdPath::kScalar);
  bool found = false;
  for (SimdPath p : paths) found = found || p == ActiveSimdPath();
  EXPECT_TRUE(found) << SimdPathName(ActiveSimdPath());
  for (SimdPath p : paths) std::printf("this CPU runs %s\n", SimdPathName(p));
}

TEST(MomentsSimd, EveryPathGivesTheScalarMomentsBitForBit8Bit) {
  const std::vector<SimdPath> paths = SupportedSimdPaths();
  int compared = 0;
  for (const Gray8Image& g : TestImages()) {
    const Intrinsics k = K(static_cast<int>(g.cols()), static_cast<int>(g.rows()));
    for (const Roi& roi : Rois(g)) {
      for (int order : {0, 1, 2, 3, 4, 5, 12}) {
        MomentOptions o;
        o.order = order;
        o.roi = roi;
        o.simd = SimdPath::kScalar;
        const Moments ref = ComputeMoments(g, k, o);
        for (SimdPath p : paths) {
          o.simd = p;
          ExpectSame(ComputeMoments(g, k, o), ref,
                     std::string(SimdPathName(p)) + " " + std::to_string(g.cols()) + "x" +
                         std::to_string(g.rows()) + " order " + std::to_string(order));
          ++compared;
        }
      }
    }
  }
  EXPECT_GT(compared, 100);
}

TEST(MomentsSimd, EveryPathGivesTheScalarMomentsBitForBitFloat) {
  // Non-integer intensities (luma of random RGB, a masked image's ramp): the double vertical pass.
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> U(0, 255);
  for (const auto& s : std::vector<std::pair<int, int>>{{480, 640}, {17, 7}, {33, 65}, {40, 101}}) {
    GrayImage f(s.first, s.second);
    for (Eigen::Index i = 0; i < f.size(); ++i) {
      f.data()[i] = 0.299f * U(rng) + 0.587f * U(rng) + 0.114f * U(rng);
    }
    const Intrinsics k = K(s.second, s.first);
    for (int order : {0, 3, 5, 12}) {
      MomentOptions o;
      o.order = order;
      o.simd = SimdPath::kScalar;
      const Moments ref = ComputeMoments(f, k, o);
      for (SimdPath p : SupportedSimdPaths()) {
        o.simd = p;
        ExpectSame(ComputeMoments(f, k, o), ref,
                   std::string(SimdPathName(p)) + " float order " + std::to_string(order));
      }
    }
  }
}

TEST(MomentsSimd, DarkBackgroundMaskIsTheSameOnEveryPath) {
  for (const Gray8Image& g : TestImages()) {
    const GrayImage f = g.cast<float>() * 0.25f;  // dark: most pixels on the ramp or below
    const GrayImage ref = MaskDarkBackground(f, 8.0, SimdPath::kScalar);
    ASSERT_GT((ref > 0).count(), 0);
    for (SimdPath p : SupportedSimdPaths()) {
      const GrayImage m = MaskDarkBackground(f, 8.0, p);
      ASSERT_EQ(m.rows(), ref.rows());
      for (Eigen::Index i = 0; i < m.size(); ++i) {
        ASSERT_EQ(m.data()[i], ref.data()[i]) << SimdPathName(p) << " pixel " << i;
      }
    }
  }
}

TEST(MomentsSimd, ScalarPathMatchesAPlainSumOfEquationOne) {
  const Gray8Image g = RenderLike(45, 77, 99);
  const Intrinsics k = K(77, 45);
  MomentOptions o;
  o.order = 5;
  o.simd = SimdPath::kScalar;
  const Moments m = ComputeMoments(g, k, o);
  for (int p = 0; p <= 5; ++p)
    for (int q = 0; p + q <= 5; ++q) {
      long double s = 0;
      for (int v = 0; v < 45; ++v)
        for (int u = 0; u < 77; ++u)
          s += std::pow(static_cast<long double>(k.x(u)), p) *
               std::pow(static_cast<long double>(k.y(v)), q) * g(v, u);
      const double want = static_cast<double>(s / 255 * k.pixel_area());
      EXPECT_NEAR(m(p, q), want, 1e-12 * std::abs(static_cast<double>(m(0, 0)))) << p << q;
    }
}

TEST(MomentsSimd, ForcedScalarCliPrintsTheSameMomentsAsTheDefault) {
  const std::string dir = test::ScratchDir("simd_cli");
  const std::vector<std::string> args = {"moments", test::SourcePath("textures/natural.png"),
                                         "--fx", "554.3", "--fy", "554.3", "--cx", "255.5",
                                         "--cy", "255.5", "--order", "5"};
  ASSERT_EQ(test::RunPmvs(args, {}, dir + "/default.json", dir + "/default.err"), 0)
      << test::Slurp(dir + "/default.err");
  ASSERT_EQ(test::RunPmvs(args, {"PMVS_SIMD=scalar"}, dir + "/scalar.json", dir + "/scalar.err"), 0)
      << test::Slurp(dir + "/scalar.err");
  const std::string a = test::Slurp(dir + "/default.json"), b = test::Slurp(dir + "/scalar.json");
  EXPECT_NE(a.find("\"moments\""), std::string::npos);
  EXPECT_EQ(a, b);
}

TEST(MomentsSimd, BadOrUnavailablePmvsSimdIsAOneLineUsageError) {
  const std::string dir = test::ScratchDir("simd_bad");
  EXPECT_EQ(test::RunPmvs({"--version"}, {"PMVS_SIMD=sse9"}, dir + "/o", dir + "/e"), 2);
  const std::string err = test::Slurp(dir + "/e");
  EXPECT_NE(err.find("PMVS_SIMD=sse9"), std::string::npos) << err;
  EXPECT_EQ(err.find('\n'), err.size() - 1) << err;  // one line
  EXPECT_EQ(test::Slurp(dir + "/o"), "");
  const std::vector<SimdPath> paths = SupportedSimdPaths();
  if (paths.back() != SimdPath::kAvx512Vnni) {
    EXPECT_EQ(test::RunPmvs({"--version"}, {"PMVS_SIMD=avx512-vnni"}, dir + "/o", dir + "/e"), 2);
    EXPECT_NE(test::Slurp(dir + "/e").find("cannot run"), std::string::npos);
  }
}

TEST(MomentsSimd, VersionNamesTheKernelsInUse) {
  const std::string dir = test::ScratchDir("simd_version");
  auto version = [&](const std::vector<std::string>& env) {
    EXPECT_EQ(test::RunPmvs({"--version"}, env, dir + "/o", dir + "/o"), 0);
    return test::Slurp(dir + "/o");
  };
  for (SimdPath p : SupportedSimdPaths()) {
    const std::string v = version({std::string("PMVS_SIMD=") + SimdPathName(p)});
    EXPECT_EQ(v.rfind("pmvs ", 0), 0u) << v;
    EXPECT_NE(v.find(std::string("(moment kernels: ") + SimdPathName(p) + ")\n"),
              std::string::npos) << v;
  }
  // Without PMVS_SIMD (or with this test's own): the set this process uses.
  const std::string v = version({});
  EXPECT_NE(v.find(std::string("(moment kernels: ") + SimdPathName(ActiveSimdPath()) + ")"),
            std::string::npos) << v;
}

}  // namespace
}  // namespace pmvs
