// core/pose.h against closed forms: every finite-difference test moves the camera with ExpTwist,
// so the exponential map itself is checked here without it. A held twist in the camera frame
// (docs/domain.md, "Frames"): a pure rotation turns about its axis by |w| t; a pure translation
// moves by v t; a screw (v along x, w along z) traces the helix x = a sin(wt)/w,
// y = a (1 - cos wt)/w, z = c t while turning by w t about z.
#include <cmath>

#include <gtest/gtest.h>

#include "core/pose.h"

namespace pmvs {
namespace {

Vector6d Twist(double vx, double vy, double vz, double wx, double wy, double wz) {
  return (Vector6d() << vx, vy, vz, wx, wy, wz).finished();
}

TEST(ExpTwist, PureRotationTurnsAboutItsAxisByItsAngle) {
  const Eigen::Vector3d axis = Eigen::Vector3d(2, -1, 2) / 3;
  const double speed = 0.9, t = 1.7;  // 1.53 rad
  const Eigen::Isometry3d T = ExpTwist(Twist(0, 0, 0, speed * axis.x(), speed * axis.y(),
                                             speed * axis.z()),
                                       t);
  // Rodrigues' formula: R = I + sin(a) [k]x + (1 - cos(a)) [k]x^2.
  Eigen::Matrix3d K;
  K << 0, -axis.z(), axis.y(), axis.z(), 0, -axis.x(), -axis.y(), axis.x(), 0;
  const double a = speed * t;
  const Eigen::Matrix3d R = Eigen::Matrix3d::Identity() + std::sin(a) * K + (1 - std::cos(a)) * K * K;
  EXPECT_LT((T.linear() - R).norm(), 1e-12);
  EXPECT_LT(T.translation().norm(), 1e-15);
  EXPECT_LT((ThetaU(T.linear()) - a * axis).norm(), 1e-12);
}

TEST(ExpTwist, PureTranslationMovesByVelocityTimesTime) {
  const Eigen::Isometry3d T = ExpTwist(Twist(0.3, -0.2, 0.05, 0, 0, 0), 2.0);
  EXPECT_LT((T.translation() - Eigen::Vector3d(0.6, -0.4, 0.1)).norm(), 1e-15);
  EXPECT_LT((T.linear() - Eigen::Matrix3d::Identity()).norm(), 1e-15);
}

TEST(ExpTwist, ScrewMotionTracesTheHelix) {
  const double a = 0.2, c = -0.05, w = 1.3;
  for (double t : {0.01, 0.5, 2.0, 4.0}) {  // up to 5.2 rad: past half a turn
    const Eigen::Isometry3d T = ExpTwist(Twist(a, 0, c, 0, 0, w), t);
    const Eigen::Vector3d helix(a * std::sin(w * t) / w, a * (1 - std::cos(w * t)) / w, c * t);
    EXPECT_LT((T.translation() - helix).norm(), 1e-12) << "t = " << t;
    const Eigen::Matrix3d Rz = Eigen::AngleAxisd(w * t, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    EXPECT_LT((T.linear() - Rz).norm(), 1e-12) << "t = " << t;
  }
}

// The same helix, integrated as a camera does: many short moves, each exp(v dt), compose to one.
TEST(ExpTwist, ComposesOverTime) {
  const Vector6d v = Twist(0.04, -0.03, 0.02, 0.3, -0.2, 0.5);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 100; ++i) T = T * ExpTwist(v, 0.01);
  const Eigen::Isometry3d once = ExpTwist(v, 1.0);
  EXPECT_LT((T.matrix() - once.matrix()).norm(), 1e-12);
}

TEST(LogTwist, InvertsExpTwist) {
  for (const Vector6d& v : {Twist(0.1, -0.2, 0.3, 0.4, -0.5, 0.6), Twist(0.1, 0, 0, 0, 0, 0),
                            Twist(0, 0, 0, 0, 2.5, 0), Twist(0.2, 0, -0.05, 0, 0, 1.3)}) {
    EXPECT_LT((LogTwist(ExpTwist(v, 1.0)) - v).norm(), 1e-10) << v.transpose();
  }
}

TEST(RotationXYZ, IsRxRyRzAndAnglesXYZInvertsIt) {
  const double rx = 0.3, ry = -0.7, rz = 1.1;
  const Eigen::Matrix3d R = RotationXYZ(rx, ry, rz);
  const Eigen::Matrix3d want = (Eigen::AngleAxisd(rx, Eigen::Vector3d::UnitX()) *
                                Eigen::AngleAxisd(ry, Eigen::Vector3d::UnitY()) *
                                Eigen::AngleAxisd(rz, Eigen::Vector3d::UnitZ()))
                                   .toRotationMatrix();
  EXPECT_LT((R - want).norm(), 1e-15);
  EXPECT_LT((AnglesXYZ(R) - Eigen::Vector3d(rx, ry, rz)).norm(), 1e-12);
}

// MoveCamera is c'_T_o = (c_T_c')^-1 c_T_o: a camera that moves forward by d sees the object
// d closer.
TEST(MoveCamera, ForwardMotionBringsTheObjectCloser) {
  Eigen::Isometry3d c_T_o = Eigen::Isometry3d::Identity();
  c_T_o.translation() = Eigen::Vector3d(0.01, 0.02, 0.8);
  const Eigen::Isometry3d moved = MoveCamera(c_T_o, Twist(0, 0, 0.1, 0, 0, 0), 0.5);
  EXPECT_LT((moved.translation() - Eigen::Vector3d(0.01, 0.02, 0.75)).norm(), 1e-15);
}

}  // namespace
}  // namespace pmvs
