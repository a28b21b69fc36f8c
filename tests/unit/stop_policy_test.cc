// The stop policy (src/loop/stop_policy.h, docs/stop_rules.md) fed synthetic frames: each rule
// fires on its evidence and not before, in the documented order, and the failure classifier
// (src/loop/failure_cause.h) gives each verdict its cause.
#include <cmath>

#include <gtest/gtest.h>

#include "core/pose.h"
#include "loop/failure_cause.h"
#include "loop/stop_policy.h"

namespace pmvs {
namespace {

constexpr double kPeriod = 1.0 / 30;

struct Feeder {
  explicit Feeder(ServoConfig c = {}) : config(c), policy(config, kPeriod) {}
  // One frame with error e, camera twist v (held, so the camera moves by exp(v dt)).
  std::optional<StopVerdict> Frame(double e, const Vector6d& v = Vector6d::Zero(),
                                   bool joint_limit = false, double plane = 1.0) {
    cmd.error_norm = e;
    cmd.tolerance = config.tolerance;
    cmd.v = v;
    FrameFacts f;
    f.cmd = &cmd;
    f.speed = v.norm();
    f.joint_limit = joint_limit;
    f.plane_distance_m = plane;
    f.camera_pose = pose;
    pose = pose * ExpTwist(v, kPeriod);
    ++frames;
    return policy.Check(f);
  }
  // One frame judged on the law's command alone (the status and message set in cmd).
  std::optional<StopVerdict> CommandOnly() {
    FrameFacts f;
    f.cmd = &cmd;
    return policy.Check(f);
  }
  ServoConfig config;
  StopPolicy policy;
  ServoCommand cmd;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  int frames = 0;
};

Vector6d Twist(double x) { return (Vector6d() << x, 0, 0, 0, 0, 0).finished(); }

TEST(StopPolicy, AnExponentialDecayRunsUntilTheTolerance) {
  Feeder f;
  std::optional<StopVerdict> v;
  // |e| = e^(-lambda t) with lambda = 0.5 (the default gain): 1 % per 0.6 frames at most.
  for (int i = 0; i < 1500 && !v; ++i) {
    const double e = std::exp(-0.5 * i * kPeriod) * 0.3;
    v = f.Frame(e, Twist(e < 1e-6 ? 0 : 1e-3 * e));
  }
  ASSERT_TRUE(v);
  EXPECT_EQ(v->status, RunStatus::kConverged);
  EXPECT_EQ(v->rule, "tolerance");
}

TEST(StopPolicy, AFloorWithTheCameraShakingInPlaceIsSettled) {
  Feeder f;
  std::optional<StopVerdict> v;
  // 50 frames of decay, then |e| jitters on a floor of 2e-5 while the camera moves back and forth
  // by 1e-3 m/s (it shakes, it does not travel).
  for (int i = 0; i < 600 && !v; ++i) {
    const double e = i < 50 ? 1e-3 * std::exp(-0.1 * i) : 2e-5 * (1 + 0.3 * std::sin(1.7 * i));
    v = f.Frame(e, Twist(i % 2 ? 1e-3 : -1e-3));
  }
  ASSERT_TRUE(v);
  EXPECT_EQ(v->status, RunStatus::kSettled) << v->message;
  EXPECT_EQ(v->rule, "settle");
  EXPECT_LE(f.frames, 50 + 100 + 2);  // one window after the floor is reached
}

TEST(StopPolicy, AFloorWithTheCameraTravellingIsNotSettledButStalls) {
  ServoConfig c;
  c.stop.no_progress_frames = 300;
  Feeder f(c);
  std::optional<StopVerdict> v;
  for (int i = 0; i < 1500 && !v; ++i) v = f.Frame(0.2 * (1 + 0.01 * std::sin(0.3 * i)), Twist(0.01));
  ASSERT_TRUE(v);
  EXPECT_EQ(v->status, RunStatus::kStalled) << v->message;
  EXPECT_EQ(v->rule, "no_progress");
  EXPECT_NEAR(f.frames, 301, 2);
}

// The shape of run 64 of the third fresh-pose set (docs/stop_rules.md, "pmvs against ViSP"): |e|
// falls to 0.27, jumps by ~pi when full-turn alpha changes branch, then falls again, but stays
// above 0.27 for more than 300 frames. Measured against the best error before the jump, that is
// "no progress"; with the law's error_jump the window restarts at the jump, the run goes on and
// converges. Without the flag the same errors stall at frame 320, 300 frames after the best.
TEST(StopPolicy, AnErrorJumpRestartsTheProgressWindow) {
  auto e_of = [](int i) {
    return i < 20 ? 0.4 - 0.0065 * i : 3.0 * std::exp(-0.006 * (i - 20));
  };
  for (bool flag : {true, false}) {
    Feeder f;
    std::optional<StopVerdict> v;
    for (int i = 0; i < 3000 && !v; ++i) {
      f.cmd.error_jump = flag && i == 20;
      v = f.Frame(e_of(i), Twist(0.1 * e_of(i)));
    }
    ASSERT_TRUE(v);
    if (flag) {
      EXPECT_EQ(v->status, RunStatus::kConverged) << v->message;
      EXPECT_GT(f.frames, 1500);
    } else {
      EXPECT_EQ(v->status, RunStatus::kStalled) << v->message;
      EXPECT_EQ(f.frames, 320);
    }
  }
}

// A climb of |e| for 200 frames (well past the older 30-frame rule) followed by a recovery: the
// default rules let it run; the older rules, switched on, call it diverged at frame 30.
TEST(StopPolicy, AClimbThatRecoversIsNotStoppedByDefault) {
  auto e_of = [](int i) { return i < 200 ? 0.3 + 0.002 * i : 0.7 * std::exp(-0.05 * (i - 200)); };
  Feeder f;
  std::optional<StopVerdict> v;
  for (int i = 0; i < 1500 && !v; ++i) v = f.Frame(e_of(i), Twist(0.1 * e_of(i)));
  ASSERT_TRUE(v);
  EXPECT_EQ(v->status, RunStatus::kConverged) << v->message;
  EXPECT_GT(f.frames, 300);

  ServoConfig old;
  old.stop.growth_frames = 30;
  old.stop.growth_factor = 5;
  Feeder g(old);
  std::optional<StopVerdict> w;
  for (int i = 0; i < 1500 && !w; ++i) w = g.Frame(e_of(i), Twist(0.1 * e_of(i)));
  ASSERT_TRUE(w);
  EXPECT_EQ(w->status, RunStatus::kDiverged);
  EXPECT_EQ(w->rule, "growth");
  EXPECT_EQ(g.frames, 31);
}

TEST(StopPolicy, ViewAndRobotEvidenceComeFirst) {
  {
    Feeder f;
    const auto v = f.Frame(0.1, Twist(0.1), false, 0.005);
    ASSERT_TRUE(v);
    EXPECT_EQ(v->status, RunStatus::kPlaneCrossed);
  }
  {
    ServoConfig c;
    c.stop.joint_limit_frames = 3;
    Feeder f(c);
    EXPECT_FALSE(f.Frame(0.1, Twist(0.1), true));
    EXPECT_FALSE(f.Frame(0.1, Twist(0.1), true));
    const auto v = f.Frame(0.1, Twist(0.1), true);
    ASSERT_TRUE(v);
    EXPECT_EQ(v->status, RunStatus::kJointLimit);
  }
  {
    Feeder f;
    f.cmd.status = LawStatus::kTargetLost;
    const auto v = f.CommandOnly();
    ASSERT_TRUE(v);
    EXPECT_EQ(v->status, RunStatus::kTargetLost);
    EXPECT_EQ(v->rule, "law");
  }
  {
    // The law's own failure (a Python law raised): law_error, with the law's message, checked
    // before the tolerance even when the error it reported is below it.
    Feeder f;
    f.cmd.status = LawStatus::kError;
    f.cmd.message = "step raised ValueError: boom";
    f.cmd.error_norm = 0;
    f.cmd.tolerance = 1;
    const auto v = f.CommandOnly();
    ASSERT_TRUE(v);
    EXPECT_EQ(v->status, RunStatus::kLawError);
    EXPECT_EQ(v->rule, "law");
    EXPECT_EQ(v->message, "step raised ValueError: boom");
    EXPECT_STREQ(RunStatusName(v->status), "law_error");
    EXPECT_STREQ(LawStatusName(LawStatus::kError), "error");
  }
}

RobotTrace Trace(int n, double tracking, double sigma, double scale, bool limit,
                 double speed = 0.05) {
  RobotTrace t;
  for (int i = 0; i < n; ++i) {
    t.tracking_error.push_back(tracking);
    t.commanded_speed.push_back(speed);
    t.sigma_min.push_back(sigma);
    t.velocity_scale.push_back(scale);
    t.joint_limit.push_back(limit);
  }
  return t;
}

TEST(FailureCause, EachVerdictGetsItsCause) {
  const std::vector<double> flat(200, 0.3), falling = [] {
    std::vector<double> e;
    for (int i = 0; i < 200; ++i) e.push_back(0.3 * std::exp(-0.01 * i));
    return e;
  }();
  const RobotTrace ok = Trace(200, 1e-3, 0.5, 1.0, false);
  auto cause = [](RunStatus s, const std::vector<double>& e, const RobotTrace& r) {
    return ClassifyFailure({s, "rule", "message"}, e, r).cause;
  };
  EXPECT_EQ(cause(RunStatus::kSettled, flat, ok), "none");
  EXPECT_EQ(cause(RunStatus::kTargetLost, flat, ok), "view");
  EXPECT_EQ(cause(RunStatus::kPlaneCrossed, flat, ok), "view");
  EXPECT_EQ(cause(RunStatus::kJointLimit, flat, ok), "robot");
  EXPECT_EQ(cause(RunStatus::kStalled, flat, ok), "law");
  EXPECT_EQ(cause(RunStatus::kMaxIterations, flat, ok), "law");
  EXPECT_EQ(cause(RunStatus::kMaxIterations, falling, ok), "budget");
  EXPECT_EQ(cause(RunStatus::kStalled, flat, Trace(200, 0.5, 0.5, 0.3, false)), "robot");
  EXPECT_EQ(cause(RunStatus::kStalled, flat, Trace(200, 1e-3, 0.01, 1.0, false)), "robot");
  EXPECT_EQ(cause(RunStatus::kMaxIterations, falling, Trace(200, 1e-3, 0.5, 1.0, true)), "robot");
  EXPECT_EQ(cause(RunStatus::kInterrupted, flat, ok), "interrupted");
  // The law failed: its cause, whatever the robot did.
  EXPECT_EQ(cause(RunStatus::kLawError, flat, ok), "law");
  EXPECT_EQ(cause(RunStatus::kLawError, flat, Trace(200, 0.5, 0.01, 0.3, true)), "law");
  // A camera at rest (commands below kJudgedSpeed) with large relative tracking errors: the
  // errors of a jittering command say nothing about the robot, so the law keeps the blame.
  EXPECT_EQ(cause(RunStatus::kStalled, flat, Trace(200, 0.9, 0.5, 1.0, false, 1e-4)), "law");
}

}  // namespace
}  // namespace pmvs
