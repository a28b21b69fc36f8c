// core/dark_background.h (servo.moments.black_level): the weight w = clamp((m - b) / b, 0, 1) with m the
// 5 x 5 neighbourhood mean, against a brute-force mean; a noisy black background is removed while
// the target's pixels, noise included, are kept exactly.
#include <algorithm>
#include <random>

#include <gtest/gtest.h>

#include "core/dark_background.h"

namespace pmvs {
namespace {

TEST(DarkBackground, MatchesBruteForceNeighbourhoodMean) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0, 40);
  GrayImage I(37, 53);
  for (Eigen::Index i = 0; i < I.size(); ++i) I.data()[i] = u(rng);
  const double b = 12;
  const GrayImage out = MaskDarkBackground(I, b);
  for (int y = 0; y < I.rows(); ++y) {
    for (int x = 0; x < I.cols(); ++x) {
      double sum = 0;
      int n = 0;
      for (int j = std::max(0, y - 2); j <= std::min<int>(I.rows() - 1, y + 2); ++j)
        for (int i = std::max(0, x - 2); i <= std::min<int>(I.cols() - 1, x + 2); ++i)
          sum += I(j, i), ++n;
      const double w = std::clamp((sum / n - b) / b, 0.0, 1.0);
      ASSERT_NEAR(out(y, x), w * I(y, x), 1e-4) << "pixel (" << x << ", " << y << ")";
    }
  }
}

TEST(DarkBackground, ConstantImagesFollowTheRamp) {
  const double b = 8;
  for (const float c : {4.0f, 8.0f, 12.0f, 16.0f, 100.0f}) {
    const GrayImage I = GrayImage::Constant(9, 11, c);
    const float want = c * static_cast<float>(std::clamp((c - b) / b, 0.0, 1.0));
    EXPECT_NEAR((MaskDarkBackground(I, b) - want).abs().maxCoeff(), 0.0f, 1e-4f) << "c = " << c;
  }
}

TEST(DarkBackground, RemovesNoisyBackgroundKeepsNoisyTarget) {
  // A 200 x 200 frame, black but for a square of 100 gray levels, then noise of sigma = 5 clipped
  // at 0 (an 8-bit sensor): the background's mean becomes sigma / sqrt(2 pi) = 2 gray levels.
  std::mt19937_64 rng(11);
  std::normal_distribution<float> n(0, 5);
  GrayImage I(200, 200);
  for (int y = 0; y < 200; ++y)
    for (int x = 0; x < 200; ++x)
      I(y, x) = std::max(
          0.0f, ((x >= 60 && x < 140 && y >= 60 && y < 140) ? 100.0f : 0.0f) + n(rng));
  const GrayImage out = MaskDarkBackground(I, 8);
  int background_left = 0, target_changed = 0;
  for (int y = 0; y < 200; ++y) {
    for (int x = 0; x < 200; ++x) {
      const bool far_out = x < 58 || x >= 142 || y < 58 || y >= 142;
      const bool far_in = x >= 62 && x < 138 && y >= 62 && y < 138;
      if (far_out && out(y, x) != 0.0f) ++background_left;
      if (far_in && out(y, x) != I(y, x)) ++target_changed;
    }
  }
  EXPECT_EQ(background_left, 0);
  EXPECT_EQ(target_changed, 0);
  // m00: the clipped background adds 33,600 px x 2 = 67,000 without the mask; with it only the
  // 2-px ring next to the square keeps its (clipped) noise, 656 px x 2 = 1,300, and the target's
  // 6400 px x 100 its zero-mean noise (+-400).
  EXPECT_GT(I.sum() - 6400 * 100.0, 50000.0);
  EXPECT_NEAR(out.sum(), 6400 * 100.0 + 1300.0, 2000.0);
}

}  // namespace
}  // namespace pmvs
