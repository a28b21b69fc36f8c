// The interaction matrices derived by moment_jets.cc (divergence of the point flow) against the
// closed forms of the literature: eq. (29) of the paper, with its omega_y sign corrected, and
// Chaumette (2004)'s L_a and L_xg for a general plane.
#include "moments/moment_jets.h"

#include <random>

#include <gtest/gtest.h>

#include "core/plane_warp.h"
#include "core/pose.h"
#include "features/feature.h"
#include "test_support.h"

namespace pmvs {
namespace {

Moments RandomMoments(int order, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> d(-1, 1);
  Moments m(order);
  for (int p = 0; p <= order; ++p)
    for (int q = 0; p + q <= order; ++q) m(p, q) = d(rng);
  m(0, 0) = 2.5;  // a positive area
  return m;
}

// Eq. (29), omega_y corrected to -p m_{p-1,q} - (p+q+3) m_{p+1,q}.
Row6d Eq29(const Moments& m, const Plane& P, int p, int q) {
  auto M = [&](int i, int j) { return (i < 0 || j < 0) ? 0.0 : m(i, j); };
  Row6d L;
  L(0) = -P.A * (p + 1) * M(p, q) - P.B * p * M(p - 1, q + 1) - P.C * p * M(p - 1, q);
  L(1) = -P.A * q * M(p + 1, q - 1) - P.B * (q + 1) * M(p, q) - P.C * q * M(p, q - 1);
  L(2) = P.A * (p + q + 3) * M(p + 1, q) + P.B * (p + q + 3) * M(p, q + 1) +
         P.C * (p + q + 2) * M(p, q);
  L(3) = q * M(p, q - 1) + (p + q + 3) * M(p, q + 1);
  L(4) = -p * M(p - 1, q) - (p + q + 3) * M(p + 1, q);
  L(5) = p * M(p - 1, q + 1) - q * M(p + 1, q - 1);
  return L;
}

TEST(MomentJetsTest, MatchesEquation29ForEveryMomentAndAGeneralPlane) {
  const Moments m = RandomMoments(7, 1);
  const Plane plane{0.3, -0.2, 1.25};
  const MomentJets jets = ComputeMomentJets(m, plane);
  ASSERT_EQ(jets.order(), 6);
  for (int p = 0; p <= 6; ++p)
    for (int q = 0; p + q <= 6; ++q) {
      EXPECT_EQ(jets(p, q).v, m(p, q));
      const Row6d expected = Eq29(m, plane, p, q);
      for (int k = 0; k < 6; ++k)
        EXPECT_NEAR(jets(p, q).L(k), expected(k), 1e-12) << "m" << p << q << " column " << k;
    }
}

TEST(MomentJetsTest, AreaAndCentroidMatchChaumette2004) {
  const Moments m = RandomMoments(5, 7);
  const Plane P{-0.4, 0.25, 1.1};
  const FeatureInput in = MakeFeatureInput(m, P, 1.0, 0);
  const double a = m(0, 0), xg = m(1, 0) / a, yg = m(0, 1) / a;
  const double n20 = in.mu(2, 0).v / a, n02 = in.mu(0, 2).v / a, n11 = in.mu(1, 1).v / a;
  const double inv_zg = P.A * xg + P.B * yg + P.C;
  // L_a = [-a A, -a B, a (3 / Zg - C), 3 a yg, -3 a xg, 0]
  Row6d La;
  La << -a * P.A, -a * P.B, a * (3 * inv_zg - P.C), 3 * a * yg, -3 * a * xg, 0;
  // L_xg = [-1/Zg, 0, xg/Zg + e1, xg yg + 4 n11, -(1 + xg^2 + 4 n20), yg], e1 = 4 (A n20 + B n11)
  // L_yg = [0, -1/Zg, yg/Zg + e2, 1 + yg^2 + 4 n02, -xg yg - 4 n11, -xg], e2 = 4 (A n11 + B n02)
  Row6d Lxg, Lyg;
  Lxg << -inv_zg, 0, xg * inv_zg + 4 * (P.A * n20 + P.B * n11), xg * yg + 4 * n11,
      -(1 + xg * xg + 4 * n20), yg;
  Lyg << 0, -inv_zg, yg * inv_zg + 4 * (P.A * n11 + P.B * n02), 1 + yg * yg + 4 * n02,
      -xg * yg - 4 * n11, -xg;
  const Jet ja = FindFeature("a").fn(in), jx = FindFeature("xg").fn(in),
            jy = FindFeature("yg").fn(in);
  for (int k = 0; k < 6; ++k) {
    EXPECT_NEAR(ja.L(k), La(k), 1e-12) << k;
    EXPECT_NEAR(jx.L(k), Lxg(k), 1e-12) << k;
    EXPECT_NEAR(jy.L(k), Lyg(k), 1e-12) << k;
  }
}

TEST(MomentJetsTest, ParallelPoseGivesTheDecoupledStructureOfEq36) {
  // At A = B = 0, C = 1/Z* and an = Z* (the desired pose), the translation block of (xn, yn, an) is
  // exactly -identity, the rotation features ignore translations, and the omega_z column is (yn,
  // -xn, 0, -sy, sx, -1) (docs/domain.md, "Where the paper's text is wrong": eq. 36 prints zeros
  // for sx and sy).
  const Intrinsics k{400, 400, 159.5, 119.5};
  Eigen::Isometry3d c_T_o = Eigen::Isometry3d::Identity();
  c_T_o.linear() = RotationXYZ(0, 0, 0.4);
  c_T_o.translation() << 0.02, -0.01, 0.8;
  const GrayImage img = WarpPlane(test::SmoothTexture(128), 0.3, c_T_o, k, PlaneWarpOptions{});
  MomentOptions mo;
  mo.order = kFeatureMomentOrder;
  const Moments m = ComputeMoments(img, k, mo);
  const double zstar = 0.8;
  const FeatureInput in = MakeFeatureInput(m, Plane{0, 0, 1 / zstar}, zstar, 0);
  const FeatureVector f = StackFeatures({"xn", "yn", "an", "sx", "sy", "alpha"}, in);
  const Eigen::Matrix3d T = f.L.topLeftCorner(3, 3);
  EXPECT_TRUE(T.isApprox(-Eigen::Matrix3d::Identity(), 1e-12)) << T;
  Eigen::VectorXd wz(6);
  wz << f.s(1), -f.s(0), 0, -f.s(4), f.s(3), -1;
  EXPECT_TRUE(f.L.col(5).isApprox(wz, 1e-12)) << f.L.col(5).transpose();
  EXPECT_NEAR(f.L.block(3, 0, 3, 3).norm(), 0, 1e-12);  // rotation features ignore translation
}

TEST(PolynomialTest, AlgebraAndDerivatives) {
  const Poly x = Poly::Monomial(1, 0), y = Poly::Monomial(0, 1);
  const Poly p = (x * x * y * 3.0 + y * 2.0 - Poly::Constant(1)) * (x + y);
  // p = 3x^3 y + 3 x^2 y^2 + 2xy + 2y^2 - x - y
  EXPECT_EQ(p.coef(3, 1), 3);
  EXPECT_EQ(p.coef(2, 2), 3);
  EXPECT_EQ(p.coef(1, 1), 2);
  EXPECT_EQ(p.coef(0, 2), 2);
  EXPECT_EQ(p.coef(1, 0), -1);
  EXPECT_EQ(p.Dx().coef(2, 1), 9);
  EXPECT_EQ(p.Dy().coef(0, 1), 4);
  EXPECT_EQ(p.Dy().coef(0, 0), -1);
}

}  // namespace
}  // namespace pmvs
