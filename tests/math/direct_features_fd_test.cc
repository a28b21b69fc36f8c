// The interaction matrices of the direct laws' features against finite differences of ray-cast
// images (core/plane_warp.h, 3 x 3 samples per pixel, the tests' smooth texture, 320 x 240, as
// tests/math/features_fd_test.cc does for the moment features): at a parallel and two tilted
// poses, (s(P + v dt) - s(P - v dt)) / (2 dt) must match L(P) v within 2e-3 of the column's norm
// for each of the 6 DOF, for
//   - the photometric Gaussian mixture at spreads the laws use (servo.pgm's final 0.01 of the
//     width is 1.6 px at 160 x 120, 3.2 px here; the extended law passes larger ones on its way),
//     with its own column dG / dlambda against (G(lambda + d) - G(lambda - d)) / (2 d);
//   - the mixture's vz column alone at the pgm law's two spreads at 320 x 240 (servo.pgm's
//     lambda_g 0.01 and lambda_g_initial 0.05 of the width: 3.2 and 16 px), against central
//     differences of renders 1 cm either side along the optical axis, to 1.5 % of the difference
//     quotient (docs/direct_laws.md, "The peer implementation's mixture": the column that an
//     interaction matrix without the density term gets wrong by 4-24 %);
//   - the discrete orthogonal moments of each family at the orders the order strategy uses
//     (servo.dom: order_min 4 to order_max 8, and the cap 20 that stalls raise it to), the
//     family's parameters placed from the image at P and held for P +- v dt;
//   - every dense feature of features/dense_feature_list.inc (the pure luminance of Collewet &
//     Marchand, eq. 12-13, its gradient from ViSP's derivative filter; the mixture; the
//     orthogonal moments) at its default settings, at the same three poses, with the plane's 1/Z
//     and with the plane's depth image.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <tuple>

#include "core/plane_warp.h"
#include "core/pose.h"
#include "features/dense_feature.h"
#include "features/gaussian_mixture.h"
#include "features/luminance.h"
#include "features/orthogonal_moments.h"
#include "fd_support.h"
#include "plane_depth.h"
#include "test_support.h"

namespace pmvs {
namespace {

const Intrinsics kK{400, 400, 159.5, 119.5};
const double kTextureWidth = 0.3;
constexpr double kDt = 1e-3;
constexpr double kLimit = 2e-3;

struct PoseCase {
  const char* name;
  Eigen::Isometry3d c_T_o;
};

Eigen::Isometry3d Pose(double rx, double ry, double rz, Eigen::Vector3d t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = RotationXYZ(rx, ry, rz);
  T.translation() = t;
  return T;
}

const PoseCase& Case(int i) {
  static const PoseCase cases[] = {
      {"parallel", Pose(0, 0, 0.3, {0.02, -0.015, 0.8})},
      {"tilted_1", Pose(0.25, -0.18, 0.1, {-0.03, 0.02, 0.75})},
      {"tilted_2", Pose(-0.3, 0.35, -0.6, {0.01, 0.03, 0.9})},
  };
  return cases[i];
}

GrayImage Render(const Eigen::Isometry3d& c_T_o) {
  static const GrayImage tex = test::SmoothTexture(256);
  PlaneWarpOptions opt;
  opt.supersample = 3;
  return WarpPlane(tex, kTextureWidth, c_T_o, kK, opt);
}

// Worst |fd - L| / |column| over the six DOF, where value(pose) gives the features.
template <class F>
double WorstColumnError(const Eigen::Isometry3d& c_T_o, const Eigen::MatrixXd& L, F value) {
  return test::WorstColumnError(test::FdColumns(c_T_o, kDt, value), L);
}

class MixtureFd : public ::testing::TestWithParam<std::tuple<int, double>> {};

TEST_P(MixtureFd, InteractionAndSpreadColumnMatchFiniteDifferences) {
  const PoseCase& c = Case(std::get<0>(GetParam()));
  const double lambda = std::get<1>(GetParam());
  const MixtureGrid grid = MakeMixtureGrid(320, 240, 10, MixtureGridStep(lambda));
  const MixtureJet j = ComputeMixtureJet(Render(c.c_T_o), kK, PlaneFromPose(c.c_T_o), lambda, grid);
  MixtureWorkspace ws;
  const double pose_err = WorstColumnError(c.c_T_o, j.L, [&](const Eigen::Isometry3d& P) {
    Eigen::VectorXd G;
    MixtureValues(Render(P), lambda, grid, ws, G);
    return G;
  });
  // The spread's own column; the kernel's radius ceil(4 lambda) is the same at lambda +- d.
  const double d = 2e-3;  // the vertical pass sums in float (dense_kernels.inc)
  ASSERT_EQ(MixtureRadius(lambda - d), MixtureRadius(lambda + d));
  const GrayImage I = Render(c.c_T_o);
  Eigen::VectorXd Gp, Gm;
  MixtureValues(I, lambda + d, grid, ws, Gp);
  MixtureValues(I, lambda - d, grid, ws, Gm);
  const Eigen::VectorXd fd = (Gp - Gm) / (2 * d);
  const double lambda_err = (fd - j.dG).cwiseAbs().maxCoeff() / j.dG.norm();
  std::printf("[fd] pgm %s lambda %.1f px (grid step %d, %d samples): pose columns %.2e, "
              "dG/dlambda %.2e\n",
              c.name, lambda, grid.step, grid.size(), pose_err, lambda_err);
  EXPECT_LT(pose_err, kLimit);
  EXPECT_LT(lambda_err, kLimit);
}

INSTANTIATE_TEST_SUITE_P(Poses, MixtureFd,
                         ::testing::Combine(::testing::Values(0, 1, 2),
                                            ::testing::Values(1.6, 3.3, 7.7)));

// The vz column at 1 cm: |fd - L_vz| / |fd|, the whole column's relative error.
class MixtureVzFd : public ::testing::TestWithParam<double> {};

TEST_P(MixtureVzFd, VzColumnMatchesRendersAlongTheOpticalAxis) {
  const double lambda = GetParam();
  const Eigen::Isometry3d c_T_o = Case(0).c_T_o;  // parallel, Z = 0.8 m
  const MixtureGrid grid = MakeMixtureGrid(320, 240, 10, MixtureGridStep(lambda));
  const MixtureJet j = ComputeMixtureJet(Render(c_T_o), kK, PlaneFromPose(c_T_o), lambda, grid);
  MixtureWorkspace ws;
  auto G = [&](double dz) {
    Vector6d v = Vector6d::Zero();
    v(2) = 1;
    Eigen::VectorXd g;
    MixtureValues(Render(MoveCamera(c_T_o, v, dz)), lambda, grid, ws, g);
    return g;
  };
  const double dz = 0.01;
  const Eigen::VectorXd fd = (G(dz) - G(-dz)) / (2 * dz);
  const double err = (fd - j.L.col(2)).norm() / fd.norm();
  std::printf("[fd] pgm vz column, lambda %.1f px (%d samples), +-1 cm: %.3f %%\n", lambda,
              grid.size(), 100 * err);
  EXPECT_LT(err, 0.015);
}

INSTANTIATE_TEST_SUITE_P(Spreads, MixtureVzFd, ::testing::Values(3.2, 16.0));

class DomFd : public ::testing::TestWithParam<std::tuple<int, DomFamily, int>> {};

TEST_P(DomFd, InteractionMatchesFiniteDifferences) {
  const PoseCase& c = Case(std::get<0>(GetParam()));
  const DomFamily f = std::get<1>(GetParam());
  const int order = std::get<2>(GetParam());
  const DomGrid grid = MakeDomGrid(320, 240, 10);
  const GrayImage I = Render(c.c_T_o);
  const DomImageStats st = ComputeDomImageStats(I, grid);
  DomAxisParameters qx, qy;
  PlaceDomParameters(f, st, st, grid, qx, qy);
  const DomBasis basis = MakeDomBasis(f, grid, order + 2, qx, qy);
  const Eigen::MatrixXd L =
      DomInteraction(ProjectDom(I, kK, basis, true), basis, kK, PlaneFromPose(c.c_T_o), order);
  const double err = WorstColumnError(c.c_T_o, L, [&](const Eigen::Isometry3d& P) {
    return DomMoments(ProjectDom(Render(P), kK, basis, false), order);
  });
  std::printf("[fd] dom %s %-10s order %2d (p %.3f %.3f, alpha %.1f %.1f, beta %.1f %.1f): %.2e\n",
              c.name, DomFamilyName(f), order, qx.p, qy.p, qx.alpha, qy.alpha, qx.beta, qy.beta,
              err);
  EXPECT_LT(err, kLimit);
}

INSTANTIATE_TEST_SUITE_P(
    Poses, DomFd,
    ::testing::Combine(::testing::Values(0, 1, 2),
                       ::testing::Values(DomFamily::kTchebichef, DomFamily::kKrawtchouk,
                                         DomFamily::kHahn),
                       ::testing::Values(4, 8, 20)),
    [](const auto& info) {
      return std::string(Case(std::get<0>(info.param)).name) + "_" +
             DomFamilyName(std::get<1>(info.param)) + "_" + std::to_string(std::get<2>(info.param));
    });

// Every dense feature of dense_feature_list.inc (features/dense_feature.h) at its default
// settings, with the plane's 1/Z and with the plane's depth image (servo.depth's maps).

class DenseFeatureFd
    : public ::testing::TestWithParam<std::tuple<std::string, int, bool>> {};

TEST_P(DenseFeatureFd, InteractionMatchesFiniteDifferences) {
  const std::string& name = std::get<0>(GetParam());
  const PoseCase& c = Case(std::get<1>(GetParam()));
  const bool map = std::get<2>(GetParam());
  const DenseFeatureInfo* info = nullptr;
  for (const DenseFeatureInfo& f : DenseFeatureRegistry()) {
    if (f.name == name) info = &f;
  }
  ASSERT_NE(info, nullptr);
  const GrayImage I = Render(c.c_T_o);
  DenseSettings settings;
  settings.reference = &I;  // parameters placed at P, held for P +- v dt
  const Plane plane = PlaneFromPose(c.c_T_o);
  const DepthImage Z = test::PlaneDepth(plane, kK, I.cols(), I.rows());
  const DenseFeatureValue f =
      info->fn(I, kK, map ? InverseDepth(Z) : InverseDepth(plane), settings);
  const double err = WorstColumnError(c.c_T_o, f.L, [&](const Eigen::Isometry3d& P) {
    return info->fn(Render(P), kK, plane, settings).s;
  });
  std::printf("[fd] %s (%s) %s, %s: %zd entries, %.2e\n", info->name.c_str(), info->law.c_str(),
              c.name, map ? "depth image" : "plane", f.s.size(), err);
  EXPECT_EQ(f.L.rows(), f.s.size());
  EXPECT_LT(err, kLimit);
}

std::vector<std::string> DenseFeatureNames() {
  std::vector<std::string> names;
  for (const DenseFeatureInfo& f : DenseFeatureRegistry()) names.push_back(f.name);
  return names;
}

INSTANTIATE_TEST_SUITE_P(
    Registry, DenseFeatureFd,
    ::testing::Combine(::testing::ValuesIn(DenseFeatureNames()), ::testing::Values(0, 1, 2),
                       ::testing::Bool()),
    [](const auto& info) {
      return std::get<0>(info.param) + "_" + Case(std::get<1>(info.param)).name +
             (std::get<2>(info.param) ? "_depth_image" : "_plane");
    });

}  // namespace
}  // namespace pmvs
