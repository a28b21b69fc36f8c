// Every feature's interaction row against finite differences of rendered images: the textured
// plane is warped (core/plane_warp.h, supersampled, no MuJoCo) at pose P and at P moved by a small
// camera twist +-v dt, and (s(P+) - s(P-)) / (2 dt) must match L_s(P) v within 0.2 % of the
// column's norm for the paper's six features (measured worst 2.1e-4, alpha; a defect the size of
// ViSP's xn row at tilted poses, 0.3-0.45 %, fails it) and 0.5 % for the others (py: 1.0e-3),
// for each of the 6 DOF, at a parallel and two tilted poses. With the dark-background
// mask (servo.moments.black_level = 8, core/dark_background.h) the mask is not exactly carried by the
// image motion (its 5 x 5 mean is taken in the image), so L holds less tightly: within 5 % for the
// paper's six features (measured worst 2.9 %, sy), 20 % for the others (px, py: 10.5 %).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <tuple>

#include "core/dark_background.h"
#include "core/plane_warp.h"
#include "core/pose.h"
#include "features/feature.h"
#include "test_support.h"

namespace pmvs {
namespace {

const Intrinsics kK{400, 400, 159.5, 119.5};
const double kTextureWidth = 0.3, kZstar = 0.8;

FeatureVector Features(const GrayImage& tex, const Eigen::Isometry3d& c_T_o,
                       const std::vector<std::string>& names, bool with_plane,
                       double black_level = 0) {
  PlaneWarpOptions opt;
  opt.supersample = 3;
  GrayImage img = WarpPlane(tex, kTextureWidth, c_T_o, kK, opt);
  if (black_level > 0) img = MaskDarkBackground(img, black_level);
  MomentOptions mo;
  mo.order = kFeatureMomentOrder;
  const Moments m = ComputeMoments(img, kK, mo);
  const Plane plane = with_plane ? PlaneFromPose(c_T_o) : Plane{};
  return StackFeatures(names, MakeFeatureInput(m, plane, kZstar, 0.02));
}

Eigen::Isometry3d Pose(double rx, double ry, double rz, Eigen::Vector3d t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = RotationXYZ(rx, ry, rz);
  T.translation() = t;
  return T;
}

struct PoseCase {
  const char* name;
  Eigen::Isometry3d c_T_o;
};

class FeaturesFdTest : public ::testing::TestWithParam<std::tuple<int, double>> {};

TEST_P(FeaturesFdTest, InteractionMatchesFiniteDifferences) {
  static const GrayImage tex = test::SmoothTexture(256);
  const PoseCase cases[] = {
      {"parallel", Pose(0, 0, 0.3, {0.02, -0.015, kZstar})},
      {"tilted_1", Pose(0.25, -0.18, 0.1, {-0.03, 0.02, 0.75})},
      {"tilted_2", Pose(-0.3, 0.35, -0.6, {0.01, 0.03, 0.9})},
  };
  const PoseCase& c = cases[std::get<0>(GetParam())];
  const double level = std::get<1>(GetParam());
  // Every registered feature; the paper's six (eq. 30) and the others are held to their own
  // tolerances, each relative to its group's column norm.
  std::vector<std::string> names;
  std::vector<bool> paper;
  for (const FeatureInfo& info : FeatureRegistry()) {
    names.push_back(info.name);
    const std::vector<std::string>& six = PaperFeatureNames();
    paper.push_back(std::find(six.begin(), six.end(), info.name) != six.end());
  }
  const FeatureVector f = Features(tex, c.c_T_o, names, true, level);
  const double dt = 1e-3;
  std::map<std::string, double> worst;
  for (int k = 0; k < 6; ++k) {
    Vector6d v = Vector6d::Zero();
    v(k) = 1;
    const FeatureVector fp = Features(tex, MoveCamera(c.c_T_o, v, dt), names, true, level);
    const FeatureVector fm = Features(tex, MoveCamera(c.c_T_o, v, -dt), names, true, level);
    const Eigen::VectorXd fd = FeatureError(fp, fm) / (2 * dt);
    const Eigen::VectorXd an = f.L.col(k);
    // The column's norm over the paper's six features (eq. 30), and over the extra ones.
    double norm6 = 0, norm_extra = 0;
    for (size_t i = 0; i < names.size(); ++i) (paper[i] ? norm6 : norm_extra) += an(i) * an(i);
    norm6 = std::sqrt(norm6), norm_extra = std::sqrt(norm_extra);
    for (size_t i = 0; i < names.size(); ++i) {
      const double ref = paper[i] ? norm6 : std::max(norm_extra, std::abs(an(i)));
      const double err = std::abs(fd(i) - an(i)) / ref;
      worst[names[i]] = std::max(worst[names[i]], err);
      const double limit = level == 0 ? (paper[i] ? 2e-3 : 5e-3) : paper[i] ? 0.05 : 0.2;
      EXPECT_LT(err, limit) << c.name << " black level " << level << " feature " << names[i]
                            << " column " << k << ": fd " << fd(i) << " vs L " << an(i);
    }
  }
  for (const auto& [name, err] : worst) {
    std::printf("[fd] %s black level %g %-5s worst |fd - L| / |column| = %.2e\n", c.name, level,
                name.c_str(), err);
  }
}

// Black level 0 (off) and 8 (the noise scenarios' value: its ramp, 8-16 gray levels, crosses the
// texture's fading edge, so the mask's edge lies on the target itself).
INSTANTIATE_TEST_SUITE_P(Poses, FeaturesFdTest,
                         ::testing::Combine(::testing::Values(0, 1, 2),
                                            ::testing::Values(0.0, 8.0)));

}  // namespace
}  // namespace pmvs
