// The moment laws' error-jump flag (ServoCommand::error_jump, docs/stop_rules.md): raised on a
// frame where full-turn alpha changes branch and |e| jumps with it, and on no other. Images are
// ray-cast (core/plane_warp.h) of an asymmetric texture turned about the optical axis
// from the taught pose, so the true alpha error of each frame is the turn.
#include <cmath>

#include <gtest/gtest.h>

#include "control/moment_feature_law.h"
#include "control/servo_law.h"
#include "core/plane_warp.h"
#include "core/pose.h"
#include "test_support.h"

namespace pmvs {
namespace {

constexpr double kZstar = 0.8, kRzStar = 10;

// The target at t, turned by rz_deg about the optical axis.
Eigen::Isometry3d TargetPose(const Eigen::Vector3d& t, double rz_deg) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = RotationXYZ(0, 0, rz_deg * M_PI / 180);
  T.translation() = t;
  return T;
}

// 160 x 120, fovy 45 deg.
const Intrinsics kK{144.85, 144.85, 79.5, 59.5};

GrayImage Render(const GrayImage& texture, const Eigen::Isometry3d& c_T_o) {
  PlaneWarpOptions o;
  o.width = 160;
  o.height = 120;
  o.supersample = 2;
  return WarpPlane(texture, 0.4, c_T_o, kK, o);
}

struct Stepper {
  explicit Stepper(const std::string& alpha) {
    texture = test::SmoothTexture(256);
    config.law = "moments";
    for (const auto& [name, mode] : AlphaModeNames()) {
      if (name == alpha) config.law_params.Mutable<MomentParams>().alpha = mode;
    }
    law = MakeServoLaw(config);
    const Eigen::Isometry3d desired = TargetPose({0, 0, kZstar}, kRzStar);
    law->Teach(Render(texture, desired), kK, PlaneFromPose(desired));
  }
  // One frame with the target turned by theta_deg about the optical axis from the taught pose.
  ServoCommand Step(double theta_deg) {
    const Eigen::Isometry3d c_T_o = TargetPose({0, 0, kZstar}, kRzStar + theta_deg);
    const GrayImage img = Render(texture, c_T_o);
    ServoFrame f;
    f.image = &img;
    f.k = kK;
    f.iteration = frame++;
    f.true_plane = PlaneFromPose(c_T_o);
    return law->Step(f);
  }
  GrayImage texture;
  ServoConfig config;
  std::unique_ptr<ServoLaw> law;
  int frame = 0;
};

double AlphaErrorDeg(const ServoCommand& c) { return c.e(5) * 180 / M_PI; }

TEST(ErrorJump, RaisedWhereFullTurnAlphaChangesBranchAndOnlyThere) {
  Stepper s("full_turn");
  // theta (deg) of each frame, and whether that frame is a jump of |e_alpha|.
  const std::vector<std::pair<double, bool>> frames = {
      {30, false},    // the first frame has nothing to jump from
      {33, false},    // motion
      {83, false},    // fast motion, 50 deg in a frame and back: |e| moves by more than 45 deg,
      {33, false},    // but e by less than 90: no change of branch
      {213, true},    // the image turned by half a turn: e_alpha 33 -> -147 deg, |e| 33 -> 147
      {215, false},   // motion on the new branch
      {178, false},   // back to 178, then across the wrap of the error at +-180:
      {182, false},   // e_alpha 178 -> -178 deg, |e| unchanged
  };
  for (const auto& [theta, jump] : frames) {
    const ServoCommand c = s.Step(theta);
    ASSERT_EQ(c.status, LawStatus::kOk) << c.message;
    EXPECT_NEAR(AlphaErrorDeg(c), std::remainder(theta, 360.0), 2.0) << theta;
    EXPECT_EQ(c.error_jump, jump) << "theta " << theta << " deg";
  }
  // A half turn from 88 to 268 deg (e_alpha 88 -> -92) leaves |e| near 90 deg: errors on both
  // sides stay comparable, so it is no jump.
  Stepper t("full_turn");
  for (double theta : {88.0, 268.0}) {
    const ServoCommand c = t.Step(theta);
    EXPECT_NEAR(AlphaErrorDeg(c), std::remainder(theta, 360.0), 2.0) << theta;
    EXPECT_FALSE(c.error_jump) << theta;
  }
}

TEST(ErrorJump, NeverRaisedWithHalfTurnAlpha) {
  Stepper s("half_turn");
  for (double theta : {30.0, 33.0, 213.0, 215.0, 88.0, 95.0, 268.0}) {
    const ServoCommand c = s.Step(theta);
    ASSERT_EQ(c.status, LawStatus::kOk) << c.message;
    EXPECT_FALSE(c.error_jump) << theta;
  }
}

}  // namespace
}  // namespace pmvs
