// Success by the true pose (src/loop/arrival.h, docs/stop_rules.md "Success by the true pose"):
// JudgeArrival on verdicts and final poses built here, at known distances from the goal. A
// settled run within the tolerance succeeds; outside it, it is settled_off_goal ("a local
// minimum" beyond kFarFactor times the tolerance); a converged run off the goal keeps its status
// but fails; any other status is no arrival and is left as it is.
#include <cmath>

#include <gtest/gtest.h>

#include "loop/arrival.h"
#include "loop/pose_error.h"

namespace pmvs {
namespace {

// The final pose error of a camera `t_mm` along (1, 2, 2)/3 and `r_deg` about (0, 0.6, 0.8) away
// from a desired camera that is itself away from the world origin.
PoseError ErrorAt(double t_mm, double r_deg) {
  Eigen::Isometry3d w_T_des = Eigen::Isometry3d::Identity();
  w_T_des.translate(Eigen::Vector3d(0.1, -0.2, 0.7));
  w_T_des.rotate(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 1, 0).normalized()));
  Eigen::Isometry3d des_T_c = Eigen::Isometry3d::Identity();
  des_T_c.translate(Eigen::Vector3d(1, 2, 2) / 3 * t_mm * 1e-3);
  des_T_c.rotate(Eigen::AngleAxisd(r_deg * M_PI / 180, Eigen::Vector3d(0, 0.6, 0.8)));
  return ComputePoseError(w_T_des, w_T_des * des_T_c);
}

StopVerdict Verdict(RunStatus status) {
  StopVerdict v;
  v.status = status;
  v.rule = "rule";
  v.message = "the stop policy's message";
  return v;
}

const SuccessConfig kTol;  // 1 mm, 0.1 deg

TEST(JudgeArrival, TheBuiltPoseErrorIsTheOneJudged) {
  const PoseError e = ErrorAt(3.0, 0.25);
  EXPECT_NEAR(e.translation_norm_mm(), 3.0, 1e-9);
  EXPECT_NEAR(e.rotation_norm_deg(), 0.25, 1e-9);
}

TEST(JudgeArrival, SettledWithinTheToleranceSucceedsUnchanged) {
  StopVerdict v = Verdict(RunStatus::kSettled);
  EXPECT_TRUE(JudgeArrival(kTol, ErrorAt(0.9, 0.09), &v));
  EXPECT_EQ(v.status, RunStatus::kSettled);
  EXPECT_EQ(v.message, "the stop policy's message");
  StopVerdict c = Verdict(RunStatus::kConverged);
  EXPECT_TRUE(JudgeArrival(kTol, ErrorAt(0.0, 0.0), &c));
  EXPECT_EQ(c.status, RunStatus::kConverged);
}

TEST(JudgeArrival, TheToleranceIsStrictOnEachAxis) {
  for (const auto& [t, r] : {std::pair{1.0001, 0.0}, std::pair{0.0, 0.1001}}) {
    StopVerdict v = Verdict(RunStatus::kSettled);
    EXPECT_FALSE(JudgeArrival(kTol, ErrorAt(t, r), &v)) << t << " mm " << r << " deg";
    EXPECT_EQ(v.status, RunStatus::kSettledOffGoal);
  }
}

TEST(JudgeArrival, SettledOffTheGoalSaysHowFarAndWhenItIsALocalMinimum) {
  StopVerdict near_goal = Verdict(RunStatus::kSettled);
  EXPECT_FALSE(JudgeArrival(kTol, ErrorAt(5.0, 0.05), &near_goal));
  EXPECT_EQ(near_goal.status, RunStatus::kSettledOffGoal);
  EXPECT_EQ(near_goal.message,
            "came to rest 5 mm, 0.05 deg from the goal (success tolerance 1 mm, 0.1 deg); "
            "the stop policy's message");
  // Beyond 10 times the tolerance, in translation or in rotation alone.
  for (const auto& [t, r] : {std::pair{10.5, 0.0}, std::pair{0.2, 1.5}}) {
    StopVerdict far = Verdict(RunStatus::kSettled);
    EXPECT_FALSE(JudgeArrival(kTol, ErrorAt(t, r), &far));
    EXPECT_EQ(far.status, RunStatus::kSettledOffGoal);
    EXPECT_NE(far.message.find("from the goal (success tolerance 1 mm, 0.1 deg): a local minimum; "),
              std::string::npos)
        << far.message;
  }
  // Just under 10 times is not yet far.
  StopVerdict edge = Verdict(RunStatus::kSettled);
  EXPECT_FALSE(JudgeArrival(kTol, ErrorAt(9.99, 0.0), &edge));
  EXPECT_EQ(edge.message.find("local minimum"), std::string::npos) << edge.message;
}

TEST(JudgeArrival, ConvergedOffTheGoalKeepsItsStatusButFails) {
  StopVerdict v = Verdict(RunStatus::kConverged);
  EXPECT_FALSE(JudgeArrival(kTol, ErrorAt(2.0, 0.05), &v));
  EXPECT_EQ(v.status, RunStatus::kConverged);
  EXPECT_EQ(v.message,
            "converged (|e| under the law's tolerance) 2 mm, 0.05 deg from the goal (success "
            "tolerance 1 mm, 0.1 deg)");
}

TEST(JudgeArrival, NoArrivalIsNoSuccessAndIsLeftAlone) {
  for (RunStatus s : {RunStatus::kMaxIterations, RunStatus::kStalled, RunStatus::kDiverged,
                      RunStatus::kTargetLost, RunStatus::kInterrupted}) {
    StopVerdict v = Verdict(s);
    EXPECT_FALSE(JudgeArrival(kTol, ErrorAt(0.0, 0.0), &v));  // even at the goal
    EXPECT_EQ(v.status, s);
    EXPECT_EQ(v.message, "the stop policy's message");
  }
}

}  // namespace
}  // namespace pmvs
