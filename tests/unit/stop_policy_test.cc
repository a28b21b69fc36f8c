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
  explicit Feeder(ServoConfig c = {}, double gain = 0.5)
      : config(c), policy(config, MakeStopWindows(config.stop, gain, kPeriod)) {}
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
  EXPECT_LE(f.frames, 50 + 120 + 2);  // one window (2 tau = 120 frames) after the floor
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

// The classifier's evidence for a run of |e| values (no error jumps unless given), with the
// windows of lambda = 0.5 at 30 Hz (trend 120 frames, robot evidence 30).
FailureCause Classify(RunStatus s, const std::vector<double>& e, const RobotTrace& r,
                      bool success = false, const std::vector<int>& jumps = {}) {
  const StopWindows w = MakeStopWindows(StopConfig{}, 0.5, kPeriod);
  return ClassifyFailure({s, "rule", "message"}, {success, &e, &jumps, w, &r});
}

TEST(FailureCause, EachVerdictGetsItsCause) {
  const std::vector<double> flat(200, 0.3), falling = [] {
    std::vector<double> e;
    for (int i = 0; i < 200; ++i) e.push_back(0.3 * std::exp(-0.01 * i));
    return e;
  }();
  const RobotTrace ok = Trace(200, 1e-3, 0.5, 1.0, false);
  auto cause = [](RunStatus s, const std::vector<double>& e, const RobotTrace& r) {
    return Classify(s, e, r).cause;
  };
  EXPECT_EQ(Classify(RunStatus::kSettled, flat, ok, true).cause, "none");
  EXPECT_EQ(Classify(RunStatus::kConverged, flat, ok, true).cause, "none");
  // Arrived, but not at the goal (loop/arrival.h): the law's.
  EXPECT_EQ(Classify(RunStatus::kConverged, flat, ok, false).cause, "law");
  EXPECT_EQ(cause(RunStatus::kSettledOffGoal, flat, ok), "law");
  EXPECT_EQ(cause(RunStatus::kTargetLost, flat, ok), "view");
  EXPECT_EQ(cause(RunStatus::kPlaneCrossed, flat, ok), "view");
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

// A joint limit is the robot's only when the law was bringing the camera home into it: |e|
// falling over the trend window. A law that pushes a joint out while |e| stays put or grows is
// going the wrong way (half-turn alpha turning the camera the wrong way round, say).
TEST(FailureCause, AJointLimitIsTheRobotsOnlyWhenTheErrorWasFallingIntoIt) {
  std::vector<double> falling, rising;
  for (int i = 0; i < 200; ++i) {
    falling.push_back(0.3 * std::exp(-0.01 * i));
    rising.push_back(0.3 + 0.001 * i);
  }
  const RobotTrace at_limit = Trace(200, 1e-3, 0.5, 1.0, true);
  const FailureCause r = Classify(RunStatus::kJointLimit, falling, at_limit);
  EXPECT_EQ(r.cause, "robot") << r.detail;
  const FailureCause l = Classify(RunStatus::kJointLimit, rising, at_limit);
  EXPECT_EQ(l.cause, "law") << l.detail;
  EXPECT_NE(l.detail.find("not falling"), std::string::npos) << l.detail;
  EXPECT_EQ(Classify(RunStatus::kJointLimit, std::vector<double>(200, 0.3), at_limit).cause, "law");
}

// The trend test starts after the last error jump: a run whose |e| fell before a branch change
// and has been flat since is not "still converging", and one that falls after it is.
TEST(FailureCause, TheTrendTestStartsAfterTheLastJump) {
  std::vector<double> flat_after, falling_after;
  for (int i = 0; i < 300; ++i) {
    const double before = 0.3 * std::exp(-0.01 * i);
    flat_after.push_back(i < 250 ? before : 2.0);
    falling_after.push_back(i < 250 ? before : 2.0 * std::exp(-0.01 * (i - 250)));
  }
  const RobotTrace ok = Trace(300, 1e-3, 0.5, 1.0, false);
  EXPECT_EQ(Classify(RunStatus::kMaxIterations, flat_after, ok, false, {250}).cause, "law");
  EXPECT_EQ(Classify(RunStatus::kMaxIterations, falling_after, ok, false, {250}).cause, "budget");
  // Without the jump, the trend window (120 frames) spans the jump: |e| "grew" from 0.3 e^-1.8.
  EXPECT_EQ(Classify(RunStatus::kMaxIterations, falling_after, ok).cause, "law");
}

// The windows follow the law's time constant tau = 1 / lambda: at lambda 0.5 and 30 Hz, 60 frames
// a tau (settle 2 tau = 120, no progress 5 tau = 300); five times slower at lambda 0.1, or at
// 150 Hz; frames when they are given.
TEST(StopWindows, AreCountedInTimeConstants) {
  const StopConfig c;
  const StopWindows a = MakeStopWindows(c, 0.5, 1.0 / 30);
  EXPECT_DOUBLE_EQ(a.tau_frames, 60);
  EXPECT_EQ(a.settle, 120);
  EXPECT_EQ(a.no_progress, 300);
  EXPECT_EQ(a.trend, 120);
  EXPECT_EQ(a.cause, 30);
  const StopWindows slow = MakeStopWindows(c, 0.1, 1.0 / 30);
  EXPECT_EQ(slow.settle, 600);
  EXPECT_EQ(slow.no_progress, 1500);
  const StopWindows fast_rate = MakeStopWindows(c, 0.5, 1.0 / 150);
  EXPECT_EQ(fast_rate.no_progress, 1500);
  StopConfig frames;
  frames.settle_frames = 100;
  frames.no_progress_frames = 0;  // off
  const StopWindows f = MakeStopWindows(frames, 0.1, 1.0 / 30);
  EXPECT_EQ(f.settle, 100);
  EXPECT_EQ(f.no_progress, 0);
  StopConfig off;
  off.settle_tau = 0;
  EXPECT_EQ(MakeStopWindows(off, 0.5, 1.0 / 30).settle, 0);
}

// The same trajectory in time, sampled at lambda 0.5 and at lambda 0.1 (five times as many
// frames): a plateau of 3 tau before the final descent stops neither run, where a window of a
// fixed 300 frames stalls the slow one.
TEST(StopPolicy, APlateauOfAFewTimeConstantsStopsNoGain) {
  for (double gain : {0.5, 0.1}) {
    for (bool fixed_frames : {false, true}) {
      ServoConfig c;
      if (fixed_frames) c.stop.no_progress_frames = 300;
      Feeder f(c, gain);
      std::optional<StopVerdict> v;
      const double tau_frames = 30 / gain;
      for (int i = 0; i < 40 * tau_frames && !v; ++i) {
        const double tau = i / tau_frames;  // time in time constants
        const double e = tau < 1 ? 0.3 * std::exp(-tau)
                                 : tau < 4 ? 0.3 * std::exp(-1.0)
                                           : 0.3 * std::exp(-1.0 - (tau - 4));
        v = f.Frame(e, Twist(e < 1e-6 ? 0 : 0.05 * e * gain));
      }
      ASSERT_TRUE(v);
      if (fixed_frames && gain < 0.5) {
        EXPECT_EQ(v->status, RunStatus::kStalled) << v->message;
      } else {
        EXPECT_EQ(v->status, RunStatus::kConverged) << "gain " << gain << ": " << v->message;
      }
    }
  }
}

// Chatter: a feature that keeps changing branch, every 40 frames, between a branch where |e| is
// 0.5 and one where it is 2.5, falling a little on each: every jump restarts the no-progress
// window, so without the chatter rule the run goes to its budget; with it, three jumps within
// the window and no progress across them end it stalled. Three jumps in the first frames of a
// run that then converges (the shape of far starts, where one third-order moment hovers at the
// threshold for a few frames) are progress across the jumps, and the run goes on.
TEST(StopPolicy, JumpsWithoutProgressAcrossThemAreChatter) {
  for (int chatter : {3, 0}) {
    ServoConfig c;
    c.stop.chatter_jumps = chatter;
    c.max_iterations = 1500;
    Feeder f(c);
    std::optional<StopVerdict> v;
    for (int i = 0; i < c.max_iterations && !v; ++i) {
      f.cmd.error_jump = i > 0 && i % 40 == 0;
      const double level = (i / 40) % 2 ? 2.5 : 0.5;
      v = f.Frame(level * (1 - 0.001 * (i % 40)), Twist(0.01));
    }
    if (chatter > 0) {
      ASSERT_TRUE(v);
      EXPECT_EQ(v->status, RunStatus::kStalled) << v->message;
      EXPECT_EQ(v->rule, "branch_chatter");
      // Once the frames before the window hold a first-branch low as deep as the window's.
      EXPECT_GT(f.frames, 300);
      EXPECT_LE(f.frames, 341);
    } else {
      EXPECT_FALSE(v) << v->rule << ": " << v->message;
    }
  }
  Feeder f;
  std::optional<StopVerdict> v;
  for (int i = 0; i < 4000 && !v; ++i) {
    f.cmd.error_jump = i == 10 || i == 12 || i == 13;
    const double e = (i >= 10 && i != 12 ? 1.0 : 2.4) * 0.9 * std::exp(-0.006 * i);
    v = f.Frame(e, Twist(0.1 * e));
  }
  ASSERT_TRUE(v);
  EXPECT_EQ(v->status, RunStatus::kConverged) << v->message;
}

}  // namespace
}  // namespace pmvs
