// Weighted photometric moments (docs/weighted_moments.md): m^w_pq = sum x^p y^q w I dA, w = exp(-K
// r^4).
//  1. The kernel against an independent brute-force double sum on a Gaussian blob (w * Gaussian is
//     not a Gaussian, so there is no simple closed form), 1e-12 relative; K = 0 against
//     ComputeMoments; the 8-bit and float paths agree; the automatic K puts w <= 1e-5 on the
//     whole border.
//  2. Every feature's interaction row from the weighted jets against finite differences of warped
//     images (core/plane_warp.h), within 1 % of each column's norm, at a parallel and two tilted
//     poses, and at two poses where the target crosses the image border. At those, the
//     unweighted L is shown to fail the same check (the constant-border assumption is broken)
//     while the weighted one passes.
#include "moments/weighted_moments.h"

#include <cmath>
#include <cstdio>
#include <map>

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/plane_warp.h"
#include "core/pose.h"
#include "features/feature.h"
#include "features/weighted_input.h"
#include "test_support.h"

namespace pmvs {
namespace {

// ---- 1. The kernel ----

const Intrinsics kBlobK{420, 410, 161.3, 118.7};

GrayImage GaussianBlob(int w, int h) {
  GrayImage img(h, w);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const double du = (u - 190.0) / 35, dv = (v - 100.0) / 22;
      img(v, u) = static_cast<float>(230 * std::exp(-0.5 * (du * du + dv * dv + 0.6 * du * dv)));
    }
  return img;
}

TEST(WeightedMomentsTest, GaussianBlobMatchesBruteForceDoubleSum) {
  const GrayImage img = GaussianBlob(320, 240);
  const double K = AutoWeightK(kBlobK, 320, 240);
  MomentOptions opt;
  opt.order = kWeightedFeatureMomentOrder;  // 8
  const Moments m = ComputeWeightedMoments(img, kBlobK, opt, K);
  ASSERT_EQ(m.order(), opt.order);
  for (int p = 0; p <= opt.order; ++p)
    for (int q = 0; p + q <= opt.order; ++q) {
      double sum = 0, abs_sum = 0;
      for (int v = 0; v < img.rows(); ++v)
        for (int u = 0; u < img.cols(); ++u) {
          const double x = (u - kBlobK.cx) / kBlobK.fx, y = (v - kBlobK.cy) / kBlobK.fy;
          const double r4 = std::pow(x * x + y * y, 2);
          const double t = std::pow(x, p) * std::pow(y, q) * std::exp(-K * r4) *
                           (static_cast<double>(img(v, u)) / 255) / (kBlobK.fx * kBlobK.fy);
          sum += t;
          abs_sum += std::abs(t);
        }
      // Relative to sum |x^p y^q w I dA|, the scale of the rounding (odd moments may be ~0).
      EXPECT_NEAR(m(p, q), sum, 1e-12 * abs_sum) << "m^w_" << p << q;
      if (p + q <= 2) {
        EXPECT_NEAR(m(p, q), sum, 1e-12 * std::abs(sum)) << "m^w_" << p << q;
      }
    }
}

TEST(WeightedMomentsTest, ZeroKIsTheOrdinaryMomentsAndEightBitMatchesFloat) {
  Gray8Image img8(240, 320);
  const GrayImage blob = GaussianBlob(320, 240);
  for (int v = 0; v < 240; ++v)
    for (int u = 0; u < 320; ++u) img8(v, u) = static_cast<std::uint8_t>(std::lround(blob(v, u)));
  const GrayImage img = img8.cast<float>();
  MomentOptions opt;
  opt.order = 9;
  opt.roi = {10, 5, 300, 230};
  const Moments plain = ComputeMoments(img, kBlobK, opt);
  const Moments w0 = ComputeWeightedMoments(img, kBlobK, opt, 0.0);
  const Moments w8 = ComputeWeightedMoments(img8, kBlobK, opt, 300.0);
  const Moments wf = ComputeWeightedMoments(img, kBlobK, opt, 300.0);
  for (int p = 0; p <= 9; ++p)
    for (int q = 0; p + q <= 9; ++q) {
      EXPECT_NEAR(w0(p, q), plain(p, q), 1e-10 * plain(0, 0) + 1e-12 * std::abs(plain(p, q)));
      EXPECT_EQ(w8(p, q), wf(p, q));
    }
  EXPECT_THROW(ComputeWeightedMoments(img, kBlobK, opt, -1.0), InputError);
  EXPECT_THROW(ComputeWeightedMoments(img, kBlobK, opt, NAN), InputError);
}

TEST(WeightedMomentsTest, AutoKVanishesOnTheWholeBorder) {
  const int W = 320, H = 240;
  const double K = AutoWeightK(kBlobK, W, H);
  // The nearest edge is the top one (cy + 1/2 = 119.2 px at fy = 410).
  EXPECT_NEAR(InscribedRadius(kBlobK, W, H), 119.2 / 410, 1e-15);
  EXPECT_NEAR(RadialWeight(K, 0, kBlobK.y(-0.5)), 1e-5, 1e-16);
  double worst = 0;
  for (int u = 0; u <= W; ++u) {
    for (double v : {-0.5, H - 0.5}) worst = std::max(worst, RadialWeight(K, kBlobK.x(u - 0.5), kBlobK.y(v)));
  }
  for (int v = 0; v <= H; ++v) {
    for (double u : {-0.5, W - 0.5}) worst = std::max(worst, RadialWeight(K, kBlobK.x(u), kBlobK.y(v - 0.5)));
  }
  EXPECT_LE(worst, 1e-5 * (1 + 1e-12));
  // grad(w)/w = -4 K r^2 (x, y): compare with a central difference of log w.
  const WeightLogGradient g = RadialWeightLogGradient(K);
  const double x = 0.13, y = -0.07, h = 1e-6;
  const double gx = (std::log(RadialWeight(K, x + h, y)) - std::log(RadialWeight(K, x - h, y))) / (2 * h);
  double px = 0;
  for (int i = 0; i <= g.gx.degree_bound(); ++i)
    for (int j = 0; j <= g.gx.degree_bound(); ++j) px += g.gx.coef(i, j) * std::pow(x, i) * std::pow(y, j);
  EXPECT_NEAR(px, gx, 1e-6 * std::abs(gx));
}

// ---- 2. Finite differences ----

const Intrinsics kK{400, 400, 159.5, 119.5};
const int kW = 320, kH = 240;
const double kZstar = 0.8;

struct PoseCase {
  const char* name;
  Eigen::Isometry3d c_T_o;
  double texture_width;
  bool crosses_border;
};

Eigen::Isometry3d Pose(double rx, double ry, double rz, Eigen::Vector3d t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = RotationXYZ(rx, ry, rz);
  T.translation() = t;
  return T;
}

GrayImage Render(const GrayImage& tex, const PoseCase& c, const Eigen::Isometry3d& c_T_o) {
  PlaneWarpOptions opt;
  opt.width = kW;
  opt.height = kH;
  opt.supersample = 3;
  return WarpPlane(tex, c.texture_width, c_T_o, kK, opt);
}

FeatureVector Features(const GrayImage& img, const Plane& plane,
                       const std::vector<std::string>& names, bool weighted) {
  MomentOptions mo;
  if (!weighted) {
    mo.order = kFeatureMomentOrder;
    return StackFeatures(names, MakeFeatureInput(ComputeMoments(img, kK, mo), plane, kZstar, 0.02));
  }
  const double K = AutoWeightK(kK, kW, kH);
  mo.order = kWeightedFeatureMomentOrder;
  const Moments mw = ComputeWeightedMoments(img, kK, mo, K);
  return StackFeatures(names, MakeWeightedFeatureInput(mw, plane, kZstar, 0.01, K));
}

// Fraction of the target's texture energy (sum of I over the plane) that is outside the image:
// rendered with a wider field of view, the same camera sees all of it.
double FractionOutside(const GrayImage& tex, const PoseCase& c) {
  PlaneWarpOptions opt;
  opt.width = 4 * kW;
  opt.height = 4 * kH;
  opt.supersample = 1;
  const Intrinsics wide{kK.fx, kK.fy, kK.cx + 1.5 * kW, kK.cy + 1.5 * kH};
  const GrayImage all = WarpPlane(tex, c.texture_width, c.c_T_o, wide, opt);
  const double inside = all.block(static_cast<int>(1.5 * kH), static_cast<int>(1.5 * kW), kH, kW).sum();
  return 1 - inside / all.sum();
}

class WeightedFdTest : public ::testing::TestWithParam<int> {};

TEST_P(WeightedFdTest, InteractionMatchesFiniteDifferences) {
  static const GrayImage tex = test::SmoothTexture(256);
  const PoseCase cases[] = {
      {"parallel", Pose(0, 0, 0.3, {0.02, -0.015, kZstar}), 0.3, false},
      {"tilted_1", Pose(0.25, -0.18, 0.1, {-0.03, 0.02, 0.75}), 0.3, false},
      {"tilted_2", Pose(-0.3, 0.35, -0.6, {0.01, 0.03, 0.9}), 0.3, false},
      // The texture is far larger than the view (1 m at ~0.8 m: the view is 0.64 x 0.48 m).
      {"border_parallel", Pose(0, 0, 0.2, {0.12, 0.05, kZstar}), 1.0, true},
      {"border_tilted", Pose(0.2, -0.25, 0.4, {-0.1, 0.08, 0.75}), 1.0, true},
  };
  const PoseCase& c = cases[GetParam()];
  const std::vector<std::string> names = {"xn", "yn", "an", "sx", "sy", "alpha",
                                          "xg", "yg", "a",  "px", "py"};
  const Plane plane = PlaneFromPose(c.c_T_o);
  const GrayImage img = Render(tex, c, c.c_T_o);
  if (c.crosses_border) {
    const double out = FractionOutside(tex, c);
    std::printf("[fd] %s: %.0f %% of the texture's intensity is outside the image\n", c.name,
                100 * out);
    EXPECT_GT(out, 0.2) << c.name << " should have a large part of the target outside the image";
  }
  const double dt = 1e-3;
  for (bool weighted : {true, false}) {
    if (!weighted && !c.crosses_border) continue;
    const FeatureVector f = Features(img, plane, names, weighted);
    std::map<std::string, double> worst;
    double worst_any = 0;
    for (int k = 0; k < 6; ++k) {
      Vector6d v = Vector6d::Zero();
      v(k) = 1;
      const Eigen::Isometry3d P = MoveCamera(c.c_T_o, v, dt), M = MoveCamera(c.c_T_o, v, -dt);
      const FeatureVector fp = Features(Render(tex, c, P), PlaneFromPose(P), names, weighted);
      const FeatureVector fm = Features(Render(tex, c, M), PlaneFromPose(M), names, weighted);
      const Eigen::VectorXd fd = FeatureError(fp, fm) / (2 * dt);
      const Eigen::VectorXd an = f.L.col(k);
      const double norm6 = an.head(6).norm(), norm_extra = an.tail(5).norm();
      for (size_t i = 0; i < names.size(); ++i) {
        const double ref = i < 6 ? norm6 : std::max(norm_extra, std::abs(an(i)));
        const double err = std::abs(fd(i) - an(i)) / ref;
        worst[names[i]] = std::max(worst[names[i]], err);
        worst_any = std::max(worst_any, err);
        if (weighted) {
          EXPECT_LT(err, 0.01) << c.name << " weighted feature " << names[i] << " column " << k
                               << ": fd " << fd(i) << " vs L " << an(i);
        }
      }
    }
    for (const auto& [name, err] : worst) {
      std::printf("[fd] %-15s %-10s %-5s worst |fd - L| / |column| = %.2e\n", c.name,
                  weighted ? "weighted" : "unweighted", name.c_str(), err);
    }
    if (!weighted) {
      // The constant-border assumption is broken: the unweighted L is far off.
      EXPECT_GT(worst_any, 0.05) << c.name << ": the unweighted L should fail the FD check";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Poses, WeightedFdTest, ::testing::Values(0, 1, 2, 3, 4));

}  // namespace
}  // namespace pmvs
