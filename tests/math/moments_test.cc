// Raw moments (eq. 1) against closed forms: a uniform rectangle, an ellipse and a Gaussian blob.
#include "moments/moments.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/error.h"
#include "features/feature.h"

namespace pmvs {
namespace {

const Intrinsics kK{500, 520, 319.5, 239.5};

// Integral of x^p over [a, b].
double PowInt(double a, double b, int p) {
  return (std::pow(b, p + 1) - std::pow(a, p + 1)) / (p + 1);
}

TEST(MomentsTest, UniformRectangleMatchesIntegralWithinMidpointBound) {
  Gray8Image img = Gray8Image::Zero(480, 640);
  const int u0 = 200, u1 = 400, v0 = 150, v1 = 300;  // inclusive pixel ranges
  img.block(v0, u0, v1 - v0 + 1, u1 - u0 + 1) = 255;
  MomentOptions opt;
  opt.order = 4;
  const Moments m = ComputeMoments(img, kK, opt);
  // The pixels cover [u0 - 1/2, u1 + 1/2] x [v0 - 1/2, v1 + 1/2] exactly.
  const double xa = kK.x(u0 - 0.5), xb = kK.x(u1 + 0.5), ya = kK.y(v0 - 0.5), yb = kK.y(v1 + 0.5);
  const double hx = 1 / kK.fx, hy = 1 / kK.fy;
  for (int p = 0; p <= 4; ++p) {
    for (int q = 0; p + q <= 4; ++q) {
      const double exact = PowInt(xa, xb, p) * PowInt(ya, yb, q);
      // Midpoint rule on each pixel: |error| <= area * (hx^2 max|f_xx| + hy^2 max|f_yy|) / 24.
      const double mx = std::max(std::abs(xa), std::abs(xb)), my = std::max(std::abs(ya), std::abs(yb));
      const double fxx = p >= 2 ? p * (p - 1) * std::pow(mx, p - 2) * std::pow(my, q) : 0;
      const double fyy = q >= 2 ? q * (q - 1) * std::pow(my, q - 2) * std::pow(mx, p) : 0;
      const double bound = (xb - xa) * (yb - ya) * (hx * hx * fxx + hy * hy * fyy) / 24 +
                           1e-14 * std::abs(exact) + 1e-18;
      EXPECT_NEAR(m(p, q), exact, bound) << "m" << p << q;
    }
  }
}

TEST(MomentsTest, GaussianBlobMatchesClosedForm) {
  // A sampled Gaussian far from the border: the midpoint rule is spectrally accurate, so the
  // relative error is at the level of the truncated tails, exp(-(8.8)^2 / 2) ~ 1e-17.
  GrayImage img(480, 640);
  const double u0 = 300.3, v0 = 250.7, su = 25, sv = 20;
  for (int v = 0; v < 480; ++v)
    for (int u = 0; u < 640; ++u)
      img(v, u) = static_cast<float>(
          255.0 * std::exp(-0.5 * (std::pow((u - u0) / su, 2) + std::pow((v - v0) / sv, 2))));
  MomentOptions opt;
  opt.order = 5;  // mu22 needs jets of order 4
  const Moments m = ComputeMoments(img, kK, opt);
  const FeatureInput in = MakeFeatureInput(m, Plane{0, 0, 1}, 1.0, 0);
  const double sx = su / kK.fx, sy = sv / kK.fy, x0 = kK.x(u0), y0 = kK.y(v0);
  const double m00 = 2 * M_PI * sx * sy;
  // Float pixels carry ~6e-8 relative rounding; the tolerance is set by that, not the formula.
  const double tol = 2e-7;
  EXPECT_NEAR(m(0, 0) / m00, 1, tol);
  EXPECT_NEAR(m(1, 0) / m00, x0, tol * std::abs(x0) + 1e-12);
  EXPECT_NEAR(m(0, 1) / m00, y0, tol * std::abs(y0) + 1e-12);
  EXPECT_NEAR(in.mu(2, 0).v / (m00 * sx * sx), 1, 1e-6);
  EXPECT_NEAR(in.mu(0, 2).v / (m00 * sy * sy), 1, 1e-6);
  EXPECT_NEAR(in.mu(1, 1).v / (m00 * sx * sy), 0, 1e-6);
  EXPECT_NEAR(in.mu(2, 2).v / (m00 * sx * sx * sy * sy), 1, 1e-5);
  EXPECT_NEAR(in.mu(3, 0).v / (m00 * std::pow(sx, 3)), 0, 1e-5);
}

TEST(MomentsTest, EllipseMatchesClosedForm) {
  // A filled ellipse rasterised with 16x16 coverage per pixel. The coverage error is at most
  // 1/256 of a pixel on the ~perimeter boundary pixels, random in sign: relative error on m00 of
  // order perimeter / (256 area) < 1e-4 here; second moments are checked to 1e-3.
  const double a = 120, b = 60, th = 0.5, uc = 330, vc = 230;
  GrayImage img = GrayImage::Zero(480, 640);
  const int n = 16;
  for (int v = 0; v < 480; ++v)
    for (int u = 0; u < 640; ++u) {
      int inside = 0;
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          const double du = u - 0.5 + (j + 0.5) / n - uc, dv = v - 0.5 + (i + 0.5) / n - vc;
          const double r = std::cos(th) * du + std::sin(th) * dv;
          const double s = -std::sin(th) * du + std::cos(th) * dv;
          inside += (r * r / (a * a) + s * s / (b * b) <= 1);
        }
      img(v, u) = 255.0f * inside / (n * n);
    }
  // Square pixels so the ellipse stays an ellipse on the normalised plane.
  const Intrinsics k{500, 500, 319.5, 239.5};
  MomentOptions opt;
  opt.order = 4;
  const Moments m = ComputeMoments(img, k, opt);
  const FeatureInput in = MakeFeatureInput(m, Plane{0, 0, 1}, 1.0, 0);
  const double A = a / k.fx, B = b / k.fx, area = M_PI * A * B;
  EXPECT_NEAR(m(0, 0) / area, 1, 1e-4);
  EXPECT_NEAR(m(1, 0) / m(0, 0), k.x(uc), 1e-6);
  EXPECT_NEAR(m(0, 1) / m(0, 0), k.y(vc), 1e-6);
  const double c = std::cos(th), s = std::sin(th);
  EXPECT_NEAR(in.mu(2, 0).v / (area / 4 * (A * A * c * c + B * B * s * s)), 1, 1e-3);
  EXPECT_NEAR(in.mu(0, 2).v / (area / 4 * (A * A * s * s + B * B * c * c)), 1, 1e-3);
  EXPECT_NEAR(in.mu(1, 1).v / (area / 4 * (A * A - B * B) * s * c), 1, 1e-3);
  // alpha (eq. 31 corrected) is the major axis angle.
  EXPECT_NEAR(FindFeature("alpha").fn(in).v, th, 1e-3);
}

TEST(MomentsTest, EightBitAndFloatAgreeAndOptionsScale) {
  Gray8Image img8(48, 64);
  GrayImage imgf(48, 64);
  for (int v = 0; v < 48; ++v)
    for (int u = 0; u < 64; ++u) imgf(v, u) = img8(v, u) = static_cast<uint8_t>((u * 7 + v * 13) % 256);
  const Intrinsics k{60, 60, 31.5, 23.5};
  MomentOptions opt;
  opt.order = 6;
  const Moments a = ComputeMoments(img8, k, opt), b = ComputeMoments(imgf, k, opt);
  MomentOptions raw = opt;
  raw.intensity_scale = 1;
  raw.pixel_area = false;
  const Moments c = ComputeMoments(img8, k, raw);
  for (int p = 0; p <= 6; ++p)
    for (int q = 0; p + q <= 6; ++q) {
      EXPECT_DOUBLE_EQ(a(p, q), b(p, q));
      EXPECT_NEAR(c(p, q) / 255 / (k.fx * k.fy), a(p, q), 1e-12 * std::abs(a(p, q)) + 1e-300);
    }
  // Plain pixel sum with p = q = 0.
  EXPECT_DOUBLE_EQ(c(0, 0), imgf.cast<double>().sum());
}

TEST(MomentsTest, RoiRestrictsThePixels) {
  Gray8Image img = Gray8Image::Constant(40, 50, 10);
  const Intrinsics k{50, 50, 24.5, 19.5};
  MomentOptions opt;
  opt.order = 2;
  opt.intensity_scale = 1;
  opt.pixel_area = false;
  opt.roi = {5, 6, 15, 26};
  EXPECT_DOUBLE_EQ(ComputeMoments(img, k, opt)(0, 0), 10.0 * 10 * 20);
  opt.roi = {5, 6, 55, 26};
  EXPECT_THROW(ComputeMoments(img, k, opt), InputError);
}

TEST(MomentsTest, BadInputGivesTypedErrors) {
  MomentOptions opt;
  EXPECT_THROW(ComputeMoments(Gray8Image(0, 0), kK, opt), InputError);
  Gray8Image img = Gray8Image::Zero(10, 10);
  EXPECT_THROW(ComputeMoments(img, Intrinsics{0, 500, 5, 5}, opt), InputError);
  EXPECT_THROW(ComputeMoments(img, Intrinsics{500, -1, 5, 5}, opt), InputError);
  try {
    ComputeMoments(img, Intrinsics{-3, 500, 5, 5}, opt);
    ADD_FAILURE() << "a negative fx was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("fx"), std::string::npos) << e.what();
  }
  opt.order = 4;
  const Moments zero = ComputeMoments(img, Intrinsics{10, 10, 4.5, 4.5}, opt);
  EXPECT_EQ(zero(0, 0), 0.0);
  EXPECT_THROW(MakeFeatureInput(zero, Plane{}, 1.0, 0), MathError);
}

}  // namespace
}  // namespace pmvs
