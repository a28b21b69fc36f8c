// The interaction matrices with a depth per pixel (servo.depth other than plane; docs/domain.md,
// "Depth"), on ray-cast images of the plane (core/plane_warp.h, the tests' smooth texture, a black
// border of at least 20 pixels around the target):
//   - the dense moments L_mpq = sum x^p y^q L_I(x, Z(x)) dA (features/dense_moment_jets.h) equal
//     the closed form of eq. (29) (moments/moment_jets.h) at 5 poses, to 1e-6 of the row's norm,
//     with the plane's own 1/Z and with a float depth image of it; and predict the change of m_pq
//     for small camera motions (central differences of renders);
//   - luminance, the Gaussian mixture and the orthogonal moments give the same L from the plane's
//     depth image as from the plane, to the float rounding of the depth (and, for the orthogonal
//     moments, of L_I: DomInteraction is the same sum by parts, features/orthogonal_moments.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "core/inverse_depth.h"
#include "core/plane_warp.h"
#include "core/pose.h"
#include "features/dense_moment_jets.h"
#include "features/gaussian_mixture.h"
#include "features/luminance.h"
#include "features/orthogonal_moments.h"
#include "moments/moment_jets.h"
#include "moments/moments.h"
#include "plane_depth.h"
#include "test_support.h"

namespace pmvs {
namespace {

const Intrinsics kK{400, 400, 159.5, 119.5};
const double kTextureWidth = 0.25;

Eigen::Isometry3d Pose(double rx, double ry, double rz, Eigen::Vector3d t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = RotationXYZ(rx, ry, rz);
  T.translation() = t;
  return T;
}

const Eigen::Isometry3d kPoses[] = {
    Pose(0, 0, 0.3, {0.02, -0.015, 0.8}),        Pose(0.25, -0.18, 0.1, {-0.03, 0.02, 0.75}),
    Pose(-0.3, 0.35, -0.6, {0.01, 0.03, 0.9}),   Pose(0.1, 0.3, 1.2, {-0.02, -0.01, 0.7}),
    Pose(-0.35, -0.2, -1.0, {0.03, 0.01, 0.85}),
};

GrayImage Render(const Eigen::Isometry3d& c_T_o) {
  static const GrayImage tex = test::SmoothTexture(256);
  PlaneWarpOptions opt;
  opt.supersample = 3;
  return WarpPlane(tex, kTextureWidth, c_T_o, kK, opt);
}

Moments Of(const GrayImage& I, int order) {
  MomentOptions o;
  o.order = order;
  return ComputeMoments(I, kK, o);
}

// Worst |a - b| over the jets' rows, relative to the row's norm.
double WorstRow(const MomentJets& a, const MomentJets& b) {
  double worst = 0;
  for (int p = 0; p <= a.order(); ++p)
    for (int q = 0; p + q <= a.order(); ++q)
      worst = std::max(worst, (a(p, q).L - b(p, q).L).norm() / b(p, q).L.norm());
  return worst;
}

TEST(DepthInteraction, DenseMomentsEqualEquation29OnThePlane) {
  for (int i = 0; i < 5; ++i) {
    const GrayImage I = Render(kPoses[i]);
    // The border term of the summation by parts needs I = 0 within 6 px of the image's edge.
    const int b = 20;
    ASSERT_EQ(I.topRows(b).maxCoeff(), 0.0f) << i;
    ASSERT_EQ(I.bottomRows(b).maxCoeff(), 0.0f) << i;
    ASSERT_EQ(I.leftCols(b).maxCoeff(), 0.0f) << i;
    ASSERT_EQ(I.rightCols(b).maxCoeff(), 0.0f) << i;
    const Plane plane = PlaneFromPose(kPoses[i]);
    const Moments m = Of(I, 4);
    const MomentJets closed = ComputeMomentJets(m, plane);  // eq. (29), order 3
    const MomentJets dense = DenseMomentJets(m, I, kK, plane, 1 / 255.0, 3);
    const DepthImage Z = test::PlaneDepth(plane, kK, I.cols(), I.rows());
    const MomentJets from_map = DenseMomentJets(m, I, kK, InverseDepth(Z), 1 / 255.0, 3);
    const double e_plane = WorstRow(dense, closed), e_map = WorstRow(from_map, closed);
    std::printf("[depth] pose %d: dense moments against eq. (29): %.2e (plane's 1/Z), %.2e (float "
                "depth image)\n",
                i, e_plane, e_map);
    EXPECT_LT(e_plane, 1e-6) << i;
    EXPECT_LT(e_map, 1e-6) << i;
    EXPECT_EQ(dense(1, 2).v, m(1, 2));
  }
}

TEST(DepthInteraction, DenseMomentsPredictTheMomentsOfMovedRenders) {
  constexpr double dt = 1e-3;
  for (int i = 0; i < 3; ++i) {
    const GrayImage I = Render(kPoses[i]);
    const Moments m = Of(I, 3);
    const DepthImage Z = test::PlaneDepth(PlaneFromPose(kPoses[i]), kK, I.cols(), I.rows());
    const MomentJets jets = DenseMomentJets(m, I, kK, InverseDepth(Z), 1 / 255.0, 3);
    double worst = 0;
    for (int k = 0; k < 6; ++k) {
      Vector6d v = Vector6d::Zero();
      v(k) = 1;
      const Moments a = Of(Render(MoveCamera(kPoses[i], v, dt)), 3);
      const Moments c = Of(Render(MoveCamera(kPoses[i], v, -dt)), 3);
      for (int p = 0; p <= 3; ++p)
        for (int q = 0; p + q <= 3; ++q) {
          const double fd = (a(p, q) - c(p, q)) / (2 * dt);
          worst = std::max(worst, std::abs(fd - jets(p, q).L(k)) / jets(p, q).L.norm());
        }
    }
    std::printf("[depth] pose %d: dense moments against central differences: %.2e of the row\n",
                i, worst);
    EXPECT_LT(worst, 2e-3) << i;
  }
}

TEST(DepthInteraction, ThePlanesDepthImageGivesThePlanesInteraction) {
  const Eigen::Isometry3d P = kPoses[1];
  const GrayImage I = Render(P);
  const Plane plane = PlaneFromPose(P);
  const DepthImage Z = test::PlaneDepth(plane, kK, I.cols(), I.rows());
  const InverseDepth map(Z);

  const Eigen::MatrixXd Lp = ComputeLuminance(I, kK, plane, 10).L;
  const Eigen::MatrixXd Lz = ComputeLuminance(I, kK, map, 10).L;
  const double lum = (Lp - Lz).norm() / Lp.norm();

  const MixtureGrid grid = MakeMixtureGrid(I.cols(), I.rows(), 10, 2);
  const Eigen::MatrixXd Gp = ComputeMixtureJet(I, kK, plane, 3.2, grid).L;
  const Eigen::MatrixXd Gz = ComputeMixtureJet(I, kK, map, 3.2, grid).L;
  const double pgm = (Gp - Gz).norm() / Gp.norm();

  double dom = 0, dom_map = 0;
  for (DomFamily f : {DomFamily::kTchebichef, DomFamily::kKrawtchouk, DomFamily::kHahn}) {
    const DomGrid g = MakeDomGrid(I.cols(), I.rows(), 10);
    DomAxisParameters qx, qy;
    const DomImageStats st = ComputeDomImageStats(I, g);
    PlaceDomParameters(f, st, st, g, qx, qy);
    const int order = 8;
    const DomBasis basis = MakeDomBasis(f, g, order + 2, qx, qy);
    // The image and its inverse (dom's authors' polarity: a white background, no uniform black
    // around the target).
    const GrayImage flipped = 255.0f - I;
    for (const GrayImage* im : {&I, &flipped}) {
      const DomProjection p = ProjectDom(*im, kK, basis, true);
      const Eigen::MatrixXd closed = DomInteraction(p, basis, kK, plane, order);
      const Eigen::MatrixXd pixels = DomInteractionPerPixel(*im, p, kK, basis, plane, order);
      const Eigen::MatrixXd pixels_map = DomInteractionPerPixel(*im, p, kK, basis, map, order);
      dom = std::max(dom, (closed - pixels).norm() / closed.norm());
      dom_map = std::max(dom_map, (closed - pixels_map).norm() / closed.norm());
    }
  }
  std::printf("[depth] the plane's depth image against the plane: luminance %.2e, mixture %.2e, "
              "orthogonal moments %.2e (%.2e from the plane's 1/Z)\n",
              lum, pgm, dom_map, dom);
  EXPECT_LT(lum, 1e-6);
  EXPECT_LT(pgm, 1e-6);
  EXPECT_LT(dom, 1e-7);  // the same sum, by parts or not, up to L_I's rounding to float
  EXPECT_LT(dom_map, 1e-6);
}

}  // namespace
}  // namespace pmvs
