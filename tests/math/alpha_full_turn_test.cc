// Full-turn alpha (servo.moments.alpha: full_turn, docs/alpha_full_turn.md) on warped images of an
// asymmetric smooth texture (core/plane_warp.h, no MuJoCo): it follows a rotation about the optical
// axis over the whole circle, where the half-turn alpha of eq. (31) folds it into (-90, 90] deg,
// and its interaction row is the half-turn one, checked against finite differences on both
// branches.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "core/plane_warp.h"
#include "core/pose.h"
#include "features/feature.h"
#include "test_support.h"

namespace pmvs {
namespace {

const Intrinsics kK{289.7, 289.7, 159.5, 119.5};
const double kWidth = 0.4, kZstar = 0.8;

const GrayImage& Texture() {
  static const GrayImage t = test::SmoothTexture(256);
  return t;
}

Eigen::Isometry3d Pose(double rx, double ry, double rz, Eigen::Vector3d t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = RotationXYZ(rx, ry, rz);
  T.translation() = t;
  return T;
}

FeatureInput Input(const Eigen::Isometry3d& c_T_o,
                   const std::optional<AlphaReference>& alpha_reference, float gain = 1) {
  PlaneWarpOptions opt;
  opt.supersample = 2;
  const GrayImage img = WarpPlane(Texture(), kWidth, c_T_o, kK, opt) * gain;
  MomentOptions mo;
  mo.order = kFeatureMomentOrder;
  FeatureInput in = MakeFeatureInput(ComputeMoments(img, kK, mo), PlaneFromPose(c_T_o), kZstar, 0);
  in.alpha_reference = alpha_reference;
  return in;
}

double Deg(double rad) { return rad * 180 / M_PI; }

// The taught image (rz* = 10 deg, as in the paper's simulation), its full-turn reference and its
// alpha both ways.
struct Taught {
  FeatureInput in;
  AlphaReference ref;
  FeatureVector s_half, s_full;
};

Taught TaughtAlpha() {
  Taught t;
  t.in = Input(Pose(0, 0, 10 * M_PI / 180, {0, 0, kZstar}), std::nullopt);
  t.ref = MakeAlphaReference(t.in);
  FeatureInput in_full = t.in;
  in_full.alpha_reference = t.ref;
  t.s_half = StackFeatures({"alpha"}, t.in);
  t.s_full = StackFeatures({"alpha"}, in_full);
  return t;
}

// The target turned by theta_deg about the optical axis from the taught pose, plus a small
// tilt and offset, at depth z.
Eigen::Isometry3d Turned(double theta_deg, double z) {
  return Pose(0.05, -0.04, (theta_deg + 10) * M_PI / 180, {0.01, -0.01, z});
}

// The target turned by theta about the optical axis from the taught pose (rz* = 10 deg, as in
// the paper's simulation), plus a small tilt: the full-turn error is theta, the half-turn error
// theta folded modulo 180 deg.
TEST(AlphaFullTurn, FollowsRotationsAboutTheOpticalAxisOverTheWholeCircle) {
  const Taught t = TaughtAlpha();
  EXPECT_EQ(t.s_half.s(0), t.s_full.s(0));  // the taught image is on its own branch
  EXPECT_DOUBLE_EQ(t.s_full.period[0], 2 * M_PI);
  for (double theta_deg : {30.0, 100.0, 150.0, 170.0, -100.0, -150.0, -170.0}) {
    const Eigen::Isometry3d c_T_o = Turned(theta_deg, kZstar);
    const FeatureVector full = StackFeatures({"alpha"}, Input(c_T_o, t.ref));
    const FeatureVector half = StackFeatures({"alpha"}, Input(c_T_o, std::nullopt));
    const double e_full = Deg(FeatureError(full, t.s_full)(0));
    const double e_half = Deg(FeatureError(half, t.s_half)(0));
    std::printf("[alpha] theta %6.1f deg: full-turn error %8.3f deg, half-turn %8.3f deg\n",
                theta_deg, e_full, e_half);
    EXPECT_NEAR(e_full, theta_deg, 2.0) << theta_deg;
    EXPECT_NEAR(e_half, std::remainder(theta_deg, 180.0), 2.0) << theta_deg;
  }
}

// The same turns seen from twice the taught depth, and at half the brightness: the third-order
// moments are then 1/32 and 1/64 of the taught ones, all below ViSP's absolute threshold (1e-6),
// so an absolute threshold would leave alpha on the taught branch and read 150 deg as -30.
// The scaled threshold (docs/alpha_full_turn.md, "The threshold") judges them on the taught
// image's scale and picks the branch as it does at Z*.
TEST(AlphaFullTurn, AFarOrDimViewPicksTheSameBranch) {
  const Taught t = TaughtAlpha();
  double largest_ref = 0;
  for (double r : t.ref.mu3) largest_ref = std::max(largest_ref, std::abs(r));
  ASSERT_GT(largest_ref, 1e-6);
  for (double gain : {1.0, 0.5}) {
    for (double theta_deg : {30.0, 150.0, -150.0, 170.0}) {
      const FeatureInput in = Input(Turned(theta_deg, 2 * kZstar), t.ref, static_cast<float>(gain));
      const double largest = std::max({std::abs(in.mu(3, 0).v), std::abs(in.mu(2, 1).v),
                                       std::abs(in.mu(1, 2).v), std::abs(in.mu(0, 3).v)});
      EXPECT_LT(largest, 1e-6) << "the far view's third-order moments: below ViSP's threshold";
      const double e = Deg(FeatureError(StackFeatures({"alpha"}, in), t.s_full)(0));
      std::printf("[alpha] at 2 Z*, gain %.1f, theta %6.1f deg: full-turn error %8.3f deg\n", gain,
                  theta_deg, e);
      EXPECT_NEAR(e, theta_deg, 2.0) << "gain " << gain << " theta " << theta_deg;
    }
  }
}

// L_alpha is the same on both branches; finite differences of the full-turn alpha agree with it
// at poses turned 150 and -170 deg (the other branch) and 20 deg (the taught one).
TEST(AlphaFullTurn, InteractionRowMatchesFiniteDifferences) {
  const AlphaReference ref = MakeAlphaReference(Input(Pose(0, 0, 0, {0, 0, kZstar}), std::nullopt));
  for (double theta_deg : {20.0, 150.0, -170.0}) {
    const Eigen::Isometry3d c_T_o =
        Pose(0.2, -0.15, theta_deg * M_PI / 180, {0.02, -0.01, 0.85});
    const FeatureVector f = StackFeatures({"alpha"}, Input(c_T_o, ref));
    const double dt = 1e-3;
    const double norm = f.L.row(0).norm();
    for (int k = 0; k < 6; ++k) {
      Vector6d v = Vector6d::Zero();
      v(k) = 1;
      const FeatureVector fp = StackFeatures({"alpha"}, Input(MoveCamera(c_T_o, v, dt), ref));
      const FeatureVector fm = StackFeatures({"alpha"}, Input(MoveCamera(c_T_o, v, -dt), ref));
      const double fd = FeatureError(fp, fm)(0) / (2 * dt);
      EXPECT_LT(std::abs(fd - f.L(0, k)), 2e-3 * norm)
          << "theta " << theta_deg << " column " << k << ": fd " << fd << " vs L " << f.L(0, k);
    }
  }
}

// The reference test reads dimensionless moments mu_pq / (m00 sigma^3): the taught image seen from
// twice as far (a quarter of the area, third-order moments 1/32) and dimmed to half has the same
// judged moments, so it picks a branch as the near one does. ViSP's absolute test (kVisp) finds
// every moment of the far, dim view below 1e-6 and gives up: a reference without a sign.
TEST(AlphaFullTurn, TheReferenceTestDoesNotDependOnTheTargetsSizeInTheImage) {
  const FeatureInput near_view = Input(Pose(0, 0, 0.3, {0, 0, kZstar}), std::nullopt);
  const FeatureInput far_dim = Input(Pose(0, 0, 0.3, {0, 0, 2 * kZstar}), std::nullopt, 0.5f);
  const AlphaReference near_ref = MakeAlphaReference(near_view);
  const AlphaReference far_ref = MakeAlphaReference(far_dim);
  const std::array<double, 4> a = near_ref.Judged(), b = far_ref.Judged();
  double largest = 0;
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(a[i], b[i], 0.02 * std::abs(a[i]) + 2e-4) << "moment " << i;
    largest = std::max(largest, std::abs(a[i]));
    std::printf("[alpha] judged mu3[%d]: near %.4g, far and dim %.4g\n", i, a[i], b[i]);
  }
  EXPECT_GT(largest, 10 * kAlphaSignThreshold);
  EXPECT_TRUE(near_ref.CanPickBranch());
  EXPECT_TRUE(far_ref.CanPickBranch());
  EXPECT_TRUE(MakeAlphaReference(near_view, AlphaThreshold::kVisp).CanPickBranch());
  EXPECT_FALSE(MakeAlphaReference(far_dim, AlphaThreshold::kVisp).CanPickBranch());
}

// A centrally symmetric target (an elliptical Gaussian blob: a half turn maps it onto itself) has
// no third-order moments: its reference cannot pick a branch, and alpha keeps its half-turn value.
TEST(AlphaFullTurn, ACentrallySymmetricTargetCannotPickABranch) {
  GrayImage blob(256, 256);
  for (int v = 0; v < 256; ++v) {
    for (int u = 0; u < 256; ++u) {
      const double x = (u + 0.5) / 256 - 0.5, y = (v + 0.5) / 256 - 0.5;
      const double c = std::cos(0.5), s = std::sin(0.5);
      const double a = c * x + s * y, b = -s * x + c * y;
      blob(v, u) = static_cast<float>(220 * std::exp(-0.5 * (a * a / 0.015 + b * b / 0.004)));
    }
  }
  PlaneWarpOptions opt;
  opt.supersample = 2;
  const Eigen::Isometry3d c_T_o = Pose(0, 0, 0, {0, 0, kZstar});
  MomentOptions mo;
  mo.order = kFeatureMomentOrder;
  const FeatureInput in = MakeFeatureInput(
      ComputeMoments(WarpPlane(blob, kWidth, c_T_o, kK, opt), kK, mo), PlaneFromPose(c_T_o), kZstar, 0);
  const AlphaReference ref = MakeAlphaReference(in);
  for (double r : ref.Judged()) EXPECT_LT(std::abs(r), 0.1 * kAlphaSignThreshold) << r;
  EXPECT_FALSE(ref.CanPickBranch());
  FeatureInput with_ref = in;
  with_ref.alpha_reference = ref;
  EXPECT_FALSE(TraceAlphaBranch(with_ref).other_branch);
}

}  // namespace
}  // namespace pmvs
