// The control law's pieces without images (src/control/twist_solver.h, moment_feature_law.h):
// ViSP's adaptive gain against its closed form, each law's time-constant gain, the DOF mask,
// v = -lambda pinv(L_sel) e against a pseudo-inverse computed independently, and the
// intensity-compensation percentile.
#include <cmath>
#include <memory>

#include <Eigen/QR>
#include <map>

#include <gtest/gtest.h>

#include "control/moment_feature_law.h"
#include "control/twist_solver.h"
#include "core/error.h"
#include "scenario/scenario.h"

namespace pmvs {
namespace {

TEST(ServoGain, ConstantOrViSPsAdaptiveGain) {
  AdaptiveGainConfig g;
  EXPECT_EQ(ServoGain(g, 0.7, 0.0), 0.7);
  EXPECT_EQ(ServoGain(g, 0.7, 5.0), 0.7);
  g.enabled = true;
  EXPECT_DOUBLE_EQ(ServoGain(g, 0.7, 0.0), g.at_zero);
  EXPECT_NEAR(ServoGain(g, 0.7, 1e6), g.at_infinity, 1e-12);
  // lambda'(0) = -slope_at_zero, by a central difference.
  const double h = 1e-6;
  EXPECT_NEAR((ServoGain(g, 0.7, h) - ServoGain(g, 0.7, -h)) / (2 * h), -g.slope_at_zero, 1e-5);
  // Monotone between the two.
  EXPECT_GT(ServoGain(g, 0.7, 0.1), ServoGain(g, 0.7, 1.0));
}

// The stop windows' time constant (docs/stop_rules.md, "Each law's time constant"): a
// proportional law's own gain (the hybrid law's moment phase: servo.moments.gain; the moment laws'
// adaptive gain: at_infinity; dom's gain, which the adaptive gain does not drive); a
// Levenberg-Marquardt law's 1 / time_constant_s, whatever its gain.
TEST(LawGain, EachLawsTimeConstant) {
  const Scenario s = LoadDefaultScenario(
      {"servo.moments.gain=0.4", "servo.weighted.gain=0.8", "servo.luminance.gain=20",
       "servo.luminance.time_constant_s=4", "servo.pgm.gain=25", "servo.pgm.time_constant_s=2.5",
       "servo.dom.gain=0.3"});
  const std::map<std::string, double> own = {{"moments", 0.4},   {"hybrid", 0.4},
                                             {"weighted_moments", 0.8}, {"luminance", 0.25},
                                             {"pgm", 0.4},       {"dom", 0.3}};
  for (bool adaptive : {false, true}) {
    for (const ServoLawInfo& info : ServoLawRegistry()) {
      ServoConfig c = s.servo;
      c.law = info.name;
      c.adaptive_gain.enabled = adaptive;
      const std::unique_ptr<ServoLaw> law = MakeServoLaw(c);
      ASSERT_TRUE(own.count(info.name)) << info.name << ": a new law; add its time constant here";
      double want = own.at(info.name);
      const bool moment_law = info.name == "moments" || info.name == "hybrid" ||
                              info.name == "weighted_moments";
      if (adaptive && moment_law) want = c.adaptive_gain.at_infinity;
      EXPECT_DOUBLE_EQ(LawGain(*law, c), want) << info.name << (adaptive ? " adaptive" : "");
    }
  }
}

TEST(DofMask, NamesSelectColumnsAndUnknownNamesFail) {
  const std::array<bool, 6> m = DofMask({"vx", "vy", "vz", "wz"});
  EXPECT_EQ(m, (std::array<bool, 6>{true, true, true, false, false, true}));
  EXPECT_THROW(DofMask({"vx", "roll"}), InputError);
}

TEST(SolveTwist, IsMinusLambdaPinvOfTheSelectedColumns) {
  Eigen::MatrixXd L(4, 6);
  L << 1, 0.2, -0.3, 0.05, 0.4, 0.1,  //
      0.1, 1.1, 0.2, -0.6, 0.02, 0.3,  //
      -0.2, 0.1, 0.9, 0.1, -0.2, 0.05,  //
      0.05, -0.1, 0.02, 0.3, 0.25, 1.2;
  const Eigen::Vector4d e(0.1, -0.05, 0.2, 0.03);
  const std::array<bool, 6> mask = DofMask({"vx", "vy", "vz", "wz"});
  const TwistSolution s = SolveTwist(L, e, mask, 0.5);
  ASSERT_FALSE(s.singular);
  Eigen::MatrixXd Ls(4, 4);
  Ls << L.col(0), L.col(1), L.col(2), L.col(5);
  const Eigen::Vector4d ref = -0.5 * Ls.completeOrthogonalDecomposition().pseudoInverse() * e;
  EXPECT_NEAR(s.v(0), ref(0), 1e-12);
  EXPECT_NEAR(s.v(1), ref(1), 1e-12);
  EXPECT_NEAR(s.v(2), ref(2), 1e-12);
  EXPECT_EQ(s.v(3), 0);
  EXPECT_EQ(s.v(4), 0);
  EXPECT_NEAR(s.v(5), ref(3), 1e-12);
  // Fewer features than controlled DOF: singular, zero twist.
  const TwistSolution under = SolveTwist(L.topRows(2), e.head(2), DofMask({"vx", "vy", "vz"}), 0.5);
  EXPECT_TRUE(under.singular);
  EXPECT_TRUE(under.v.isZero());
}

TEST(TargetPercentile90, OfThePixelsAboveTheBackground) {
  GrayImage I = GrayImage::Zero(10, 100);  // 1000 pixels, 900 of them background (0)
  for (int c = 0; c < 100; ++c) I(0, c) = 10.0f + c;  // 100 target pixels: 10 .. 109
  // The 90th percentile (index 0.9 * 99 = 89 of the sorted target pixels): 10 + 89.
  EXPECT_FLOAT_EQ(TargetPercentile90(I), 99.0f);
  EXPECT_EQ(TargetPercentile90(GrayImage::Zero(4, 4)), 0.0);
}

}  // namespace
}  // namespace pmvs
