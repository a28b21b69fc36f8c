// Why the finite-difference checks of the interaction matrices use a smooth synthetic texture and
// supersampled warps (docs/domain.md, "Aliasing"): a moment sums every pixel, so pixels that
// flicker as the image moves put the sampling grid into (s(P + v dt) - s(P - v dt)) / 2 dt. This
// measures |fd - L| / |column| for the paper's six features at one tilted pose, with 1 and 3 x 3
// samples per pixel, on the shipped textures and on the tests' smooth texture, and checks that
// the error falls with supersampling and is smallest on the smooth texture.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "core/plane_warp.h"
#include "core/pose.h"
#include "features/feature.h"
#include "io/image_io.h"
#include "moments/moments.h"
#include "test_support.h"

namespace pmvs {
namespace {

const Intrinsics kK{400, 400, 159.5, 119.5};  // 320 x 240
const std::vector<std::string> kNames = {"xn", "yn", "an", "sx", "sy", "alpha"};

FeatureVector Features(const GrayImage& tex, const Eigen::Isometry3d& c_T_o, int supersample) {
  PlaneWarpOptions opt;
  opt.supersample = supersample;
  MomentOptions mo;
  mo.order = kFeatureMomentOrder;
  const Moments m = ComputeMoments(WarpPlane(tex, 0.3, c_T_o, kK, opt), kK, mo);
  return StackFeatures(kNames, MakeFeatureInput(m, PlaneFromPose(c_T_o), 0.8, 0.02));
}

// The worst |fd - L| / |column of L| over the six features and the six DOF.
double WorstFdError(const GrayImage& tex, int supersample) {
  Eigen::Isometry3d c_T_o = Eigen::Isometry3d::Identity();
  c_T_o.linear() = RotationXYZ(0.25, -0.18, 0.1);
  c_T_o.translation() << -0.03, 0.02, 0.75;
  const FeatureVector f = Features(tex, c_T_o, supersample);
  const double dt = 1e-3;
  double worst = 0;
  for (int k = 0; k < 6; ++k) {
    Vector6d v = Vector6d::Zero();
    v(k) = 1;
    const Eigen::VectorXd fd = FeatureError(Features(tex, MoveCamera(c_T_o, v, dt), supersample),
                                            Features(tex, MoveCamera(c_T_o, v, -dt), supersample)) /
                               (2 * dt);
    worst = std::max(worst, (fd - f.L.col(k)).cwiseAbs().maxCoeff() / f.L.col(k).norm());
  }
  return worst;
}

GrayImage TextureGray(const std::string& file) {
  return ReadGrayImage(test::SourcePath("textures/" + file));
}

TEST(FdAliasing, SupersamplingAndASmoothTextureKeepTheGridOutOfFiniteDifferences) {
  std::vector<std::pair<std::string, GrayImage>> textures = {
      {"smooth (tests)", test::SmoothTexture(256)},
      {"natural.png", TextureGray("natural.png")},
      {"graffiti.png", TextureGray("graffiti.png")}};
  double smooth3 = 0;
  for (const auto& [name, tex] : textures) {
    const double e1 = WorstFdError(tex, 1), e3 = WorstFdError(tex, 3);
    std::printf("[aliasing] %-15s worst |fd - L| / |column|: supersample 1 %.2e, 3 x 3 %.2e\n",
                name.c_str(), e1, e3);
    EXPECT_LT(e3, e1) << name;
    if (smooth3 == 0) {
      smooth3 = e3;
    } else {
      EXPECT_LT(smooth3, e3) << name;
    }
  }
  EXPECT_LT(smooth3, 1e-3);  // the bound features_fd_test relies on
}

}  // namespace
}  // namespace pmvs
