// The laws' interaction matrices with a depth map on 3D structure (docs/3d_scenes.md), against
// finite differences of renders: the textured target draped on the relief (amplitude 5 % of the
// 0.8 m depth) and on the fold (150 deg), rendered exactly by tests/support/surface_warp.h with
// 3 x 3 samples per pixel, 320 x 240, at a parallel and a tilted pose. For each feature a law
// servoes on (the photometric moments' features of eq. (30) in the dense form, and every dense
// feature of features/dense_feature_list.inc), L computed with the render's depth map
// (servo.depth: current) predicts (s(P + v dt) - s(P - v dt)) / (2 dt) within 2e-3 of the
// column's norm for each of the 6 DOF: the tolerance of the plane's checks
// (tests/math/direct_features_fd_test.cc). The surface has no depth edge (it extends beyond the
// texture), so every pixel is away from one. The same L with the base plane's depth
// (servo.depth: plane, the paper's assumption) is printed beside it: what the plane costs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "core/plane_warp.h"
#include "core/pose.h"
#include "features/dense_feature.h"
#include "features/dense_moment_jets.h"
#include "features/feature.h"
#include "moments/moments.h"
#include "fd_support.h"
#include "surface_warp.h"
#include "test_support.h"

namespace pmvs {
namespace {

const Intrinsics kK{400, 400, 159.5, 119.5};
constexpr double kTextureWidth = 0.3, kDt = 1e-3, kLimit = 2e-3;

Eigen::Isometry3d Pose(double rx, double ry, double rz, Eigen::Vector3d t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = RotationXYZ(rx, ry, rz);
  T.translation() = t;
  return T;
}

TargetShape Shape(const std::string& name) {
  TargetShape s;
  if (name == "relief") {
    s.kind = TargetShapeKind::kRelief;
    s.amplitude_m = 0.04;
  } else if (name == "fold") {
    s.kind = TargetShapeKind::kFold;
    s.angle_deg = 150;
  }
  return s;
}

GrayImage Render(const TargetShape& s, const Eigen::Isometry3d& c_T_o, DepthImage* Z = nullptr) {
  static const GrayImage tex = test::SmoothTexture(256);
  return test::WarpSurface(tex, kTextureWidth, s, c_T_o, kK, 320, 240, 3, Z);
}

struct Value {
  Eigen::VectorXd s;
  Eigen::MatrixXd L;
};
using Feature = std::function<Value(const GrayImage&, const InverseDepth&)>;

std::vector<std::pair<std::string, Feature>> Features(const GrayImage& at_P) {
  std::vector<std::pair<std::string, Feature>> out;
  MomentOptions o;
  o.order = kFeatureMomentOrder;
  const double a_star = ComputeMoments(at_P, kK, o)(0, 0);
  out.push_back({"moments", [o, a_star](const GrayImage& I, const InverseDepth& zi) {
                   const Moments m = ComputeMoments(I, kK, o);
                   FeatureInput in;
                   in.m = DenseMomentJets(m, I, kK, zi, o.intensity_scale, kFeatureMomentOrder - 1);
                   in.mu = CentredMomentJets(in.m);
                   in.zstar = 0.8;
                   in.area_star = a_star;
                   const FeatureVector f = StackFeatures(PaperFeatureNames(), in);
                   return Value{f.s, f.L};
                 }});
  for (const DenseFeatureInfo& f : DenseFeatureRegistry()) {
    out.push_back({f.name, [f, &at_P](const GrayImage& I, const InverseDepth& zi) {
                     DenseSettings ds;
                     ds.reference = &at_P;  // parameters placed at P, held for P +- v dt
                     DenseFeatureValue v = f.fn(I, kK, zi, ds);
                     return Value{v.s, v.L};
                   }});
  }
  return out;
}


// The 12 renders of the central differences around c_T_o, made once for every feature and found
// again by their pose.
class MovedRenders {
 public:
  MovedRenders(const TargetShape& sh, const Eigen::Isometry3d& c_T_o) {
    test::FdColumns(c_T_o, kDt, [&](const Eigen::Isometry3d& P) {
      moved_.push_back({P, Render(sh, P)});
      return Eigen::VectorXd();
    });
  }
  const GrayImage& at(const Eigen::Isometry3d& P) const {
    for (const auto& [pose, image] : moved_)
      if (pose.matrix() == P.matrix()) return image;
    throw std::logic_error("no render at this pose");
  }

 private:
  std::vector<std::pair<Eigen::Isometry3d, GrayImage>> moved_;
};

class ShapeFd : public ::testing::TestWithParam<std::tuple<std::string, int>> {};

TEST_P(ShapeFd, EachLawsFeatureWithTheDepthMapMatchesFiniteDifferences) {
  const TargetShape sh = Shape(std::get<0>(GetParam()));
  const Eigen::Isometry3d c_T_o = std::get<1>(GetParam()) == 0
                                      ? Pose(0, 0, 0.3, {0.02, -0.015, 0.8})
                                      : Pose(0.2, -0.15, 0.1, {-0.03, 0.02, 0.78});
  DepthImage Z;
  const GrayImage I = Render(sh, c_T_o, &Z);
  const Plane base = PlaneFromPose(c_T_o);
  const MovedRenders moved(sh, c_T_o);
  const Plane any{0, 0, 1};  // s does not depend on the depth
  for (const auto& [name, f] : Features(I)) {
    const Eigen::MatrixXd fd = test::FdColumns(
        c_T_o, kDt, [&](const Eigen::Isometry3d& P) { return f(moved.at(P), any).s; });
    const double with_map = test::WorstColumnError(fd, f(I, InverseDepth(Z)).L);
    const double with_plane = test::WorstColumnError(fd, f(I, InverseDepth(base)).L);
    std::printf("[shape fd] %-6s pose %d %-18s: depth map %.2e, base plane %.2e\n",
                std::get<0>(GetParam()).c_str(), std::get<1>(GetParam()), name.c_str(), with_map,
                with_plane);
    EXPECT_LT(with_map, kLimit) << name;
  }
}

INSTANTIATE_TEST_SUITE_P(Shapes, ShapeFd,
                         ::testing::Combine(::testing::Values("relief", "fold"),
                                            ::testing::Values(0, 1)),
                         [](const auto& info) {
                           return std::get<0>(info.param) + "_pose" +
                                  std::to_string(std::get<1>(info.param));
                         });

// The blocks (step 0.02 m, 4 x 4 cells at 4 levels), whose walls are depth edges where the
// camera's motion uncovers and hides surface, so brightness constancy, on which every L rests,
// breaks there. Luminance's L with the depth map is checked per pixel: at pixels more than 3 px
// from a depth edge (no jump over 5 mm within 3 px) it predicts the change of intensity within
// the plane checks' 2e-3 of the column's norm; within 3 px of an edge its error is printed, as
// measured, and so is the error of every feature that sums over the image.
TEST(ShapeFdBlocks, AwayFromTheWallsLuminancesLMatchesFiniteDifferences) {
  TargetShape sh;
  sh.kind = TargetShapeKind::kBlocks;
  sh.step_m = 0.02;
  const Eigen::Isometry3d c_T_o = Pose(0.12, -0.1, 0.2, {0.01, -0.02, 0.8});
  DepthImage Z;
  const GrayImage I = Render(sh, c_T_o, &Z);
  const MovedRenders moved(sh, c_T_o);
  const Plane any{0, 0, 1};
  for (const auto& [name, f] : Features(I)) {
    const Eigen::MatrixXd fd = test::FdColumns(
        c_T_o, kDt, [&](const Eigen::Isometry3d& P) { return f(moved.at(P), any).s; });
    const Eigen::MatrixXd L = f(I, InverseDepth(Z)).L;
    if (name != "luminance") {
      std::printf("[shape fd] blocks %-18s: depth map %.2e (with the walls)\n", name.c_str(),
                  test::WorstColumnError(fd, L));
      continue;
    }
    const int border = DenseSettings().border_px, w = I.cols() - 2 * border;
    double away = 0, near = 0;
    int n_away = 0, n_near = 0;
    for (int v = border; v < I.rows() - border; ++v)
      for (int u = border; u < I.cols() - border; ++u) {
        bool edge = false;
        for (int dv = -3; dv <= 3 && !edge; ++dv)
          for (int du = -3; du <= 3 && !edge; ++du)
            edge = std::abs(Z(v + dv, u + du) - Z(v, u)) > 5e-3;
        const int r = (v - border) * w + (u - border);
        double e = 0;
        for (int k = 0; k < 6; ++k)
          e = std::max(e, std::abs(fd(r, k) - L(r, k)) / L.col(k).norm());
        (edge ? near : away) = std::max(edge ? near : away, e);
        ++(edge ? n_near : n_away);
      }
    std::printf("[shape fd] blocks luminance: %d pixels away from the walls %.2e, %d near them "
                "%.2e\n", n_away, away, n_near, near);
    EXPECT_GT(n_near, 1000);
    EXPECT_GT(n_away, 30000);
    EXPECT_LT(away, kLimit);
  }
}

// On the plane the surface renderer is core/plane_warp.h's: the same image to float rounding.
TEST(SurfaceWarp, OnThePlaneItIsThePlaneWarp) {
  const Eigen::Isometry3d c_T_o = Pose(0.2, -0.15, 0.1, {-0.03, 0.02, 0.78});
  PlaneWarpOptions opt;
  opt.supersample = 3;
  const GrayImage a = WarpPlane(test::SmoothTexture(256), kTextureWidth, c_T_o, kK, opt);
  const GrayImage b = Render(TargetShape(), c_T_o);
  EXPECT_LT((a - b).abs().maxCoeff(), 1e-3);
}

}  // namespace
}  // namespace pmvs
