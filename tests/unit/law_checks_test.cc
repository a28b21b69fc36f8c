// The laws' shared checks (control/law_checks.h): each sets the status and message the run ends
// with, and lets a good frame through untouched.
#include <gtest/gtest.h>

#include <cmath>

#include "control/law_checks.h"

namespace pmvs {
namespace {

TEST(LawChecks, TargetLostBelowTheFractionAndOnNaN) {
  ServoCommand ok, lost, nan;
  EXPECT_TRUE(TargetVisible(0.5, 1.0, 0.5, ok));  // at the fraction: still visible
  EXPECT_EQ(ok.status, LawStatus::kOk);
  EXPECT_FALSE(TargetVisible(0.49, 1.0, 0.5, lost));
  EXPECT_EQ(lost.status, LawStatus::kTargetLost);
  EXPECT_EQ(lost.message, "m00 = 0.490000 < 0.500000 m00*");
  EXPECT_FALSE(TargetVisible(NAN, 1.0, 0.5, nan));
  EXPECT_EQ(nan.status, LawStatus::kTargetLost);
}

TEST(LawChecks, NonFiniteInTheErrorOrTheMatrix) {
  const Eigen::VectorXd e = Eigen::VectorXd::Ones(3);
  Eigen::MatrixXd L = Eigen::MatrixXd::Identity(3, 6);
  ServoCommand ok, bad;
  EXPECT_TRUE(AllFinite(e, L, "features", ok));
  L(2, 4) = INFINITY;
  EXPECT_FALSE(AllFinite(e, L, "features or interaction matrix", bad));
  EXPECT_EQ(bad.status, LawStatus::kNonFinite);
  EXPECT_EQ(bad.message, "non-finite features or interaction matrix");
}

TEST(LawChecks, ASingularSolveGivesNoTwist) {
  const Eigen::VectorXd e = Eigen::VectorXd::Ones(2);
  Eigen::MatrixXd L = Eigen::MatrixXd::Zero(2, 6);
  L(0, 0) = 1;
  L(1, 0) = 1;  // two equal rows: rank 1 on vx, vy
  const TwistSolution sol = SolveTwist(L, e, {true, true, false, false, false, false}, 0.5);
  ServoCommand out;
  EXPECT_FALSE(AcceptTwist(sol, "interaction matrix", out));
  EXPECT_EQ(out.status, LawStatus::kSingular);
  EXPECT_EQ(out.v, Vector6d::Zero());
  EXPECT_EQ(out.message.rfind("interaction matrix singular (condition ", 0), 0u);
  L(1, 0) = 0;
  L(1, 1) = 2;
  ServoCommand good;
  const TwistSolution fine = SolveTwist(L, e, {true, true, false, false, false, false}, 0.5);
  EXPECT_TRUE(AcceptTwist(fine, "interaction matrix", good));
  EXPECT_NEAR(good.v(0), -0.5, 1e-12);  // v = -lambda pinv(L) e
  EXPECT_NEAR(good.v(1), -0.25, 1e-12);
  EXPECT_DOUBLE_EQ(good.condition, 2.0);
}

}  // namespace
}  // namespace pmvs
