// servo.moments.black_level: keep a noisy dark background out of the moments. Moments weight every pixel by
// x^p y^q (eq. 1), so sensor noise on the black background around the target, far from the image
// centre, dominates the third-order invariants sx, sy and alpha. Each pixel is multiplied by
// w = clamp((m - b) / b, 0, 1), with m the mean of its 5 x 5 neighbourhood and b = `level`:
// background (m <= b) becomes 0, the target (m >= 2 b) keeps its value, and the ramp between keeps
// the image continuous.
//
// Why a neighbourhood mean and not the pixel itself: the mean of 25 pixels has noise sigma / 5,
// so with b >= 1.5 sigma (7.5 of its standard deviations) no background pixel passes but those
// within 2 px of the target, and the target's pixels keep their zero-mean noise, nearly unbiased
// (w hardly depends on the pixel's own noise). A per-pixel map such as max(0, I - b) is convex: it
// biases every pixel within ~2 sigma of b. Why a ramp: a hard cut at m = b aliases, pixels
// toggling as the image moves (docs/domain.md, "Aliasing").
//
// Noise-free, the equilibrium is unchanged (at the desired pose I = I*, so s = s*); with noise,
// the few pixels on the ramp pick up a small bias (w is not linear). L holds approximately:
// the target is unchanged, but the mask's edge moves with the 5 x 5 mean, not exactly with the
// texture (tests/math/features_fd_test.cc). The alternatives' errors, measured:
// docs/robustness.md, "Beyond the paper: the dark-background mask".
#pragma once
#include "core/image.h"
#include "core/simd_dispatch.h"

namespace pmvs {

GrayImage MaskDarkBackground(const GrayImage& image, double level);
// With the loops of a given instruction set (the scalar ones where this CPU lacks it); every set
// gives the same image bit for bit (tests/unit/moments_simd_test.cc).
GrayImage MaskDarkBackground(const GrayImage& image, double level, SimdPath path);

}  // namespace pmvs
