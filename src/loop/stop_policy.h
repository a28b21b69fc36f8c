// When a servo run stops, and why (docs/stop_rules.md). One object, fed one frame at a time,
// checked before anything reaches the robot. Every rule names itself in the verdict, so
// summary.json and a campaign's results.csv say which rule ended a run. The rules, in the order
// they are checked:
//   signal          SIGINT/SIGTERM                                     -> interrupted
//   law             the law's own status: target lost, singular, NaN, its own failure
//                                                                      -> target_lost, ..., law_error
//   border          target on the image border, border.policy stop     -> border
//   plane           optical centre within min_plane_distance_m of the target plane -> plane_crossed
//   tolerance       |e| < tolerance and the camera nearly still        -> converged
//   joint_limit     a joint held at a limit for joint_limit_frames     -> joint_limit
//   settle          |e| stopped decreasing, the camera at rest over the window -> settled
//   branch_chatter  chatter_jumps error jumps within the no-progress window -> stalled
//   no_progress     the best |e| has not improved over the no-progress window -> stalled
//   growth          the older heuristics (off by default)              -> diverged
//   max_iterations  the budget ran out                                 -> max_iterations
// The windows are counted in the law's time constant tau = 1 / lambda (StopWindows). The settle
// and no-progress windows count from the last frame where the law reported an error jump (a
// feature changed branch, ServoCommand::error_jump): errors on either side of it are not
// comparable.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "control/servo_law.h"
#include "loop/run_status.h"

namespace pmvs {

// What the policy sees at one frame.
struct FrameFacts {
  const ServoCommand* cmd = nullptr;
  double speed = 0;          // max(|v|, the robot's own speed): compared with still_velocity
  bool interrupted = false;
  bool border_touch = false;
  bool joint_limit = false;  // a joint was held at a position limit on the way to this frame
  double plane_distance_m = INFINITY;  // optical centre to the target plane, > 0 in front of it
  Eigen::Isometry3d camera_pose = Eigen::Isometry3d::Identity();  // world_T_camera now
};

struct StopVerdict {
  RunStatus status = RunStatus::kMaxIterations;
  std::string rule;     // the rule's name above
  std::string message;  // one line, for summary.json
};

// The failure classifier's windows (loop/failure_cause.h), in time constants: "still converging"
// is judged over the last kTrendTau, the robot's evidence over the last kCauseTau (at lambda 0.5
// and 30 Hz, 120 and 30 frames).
constexpr double kTrendTau = 2.0;
constexpr double kCauseTau = 0.5;

// The frame-counted windows of one run, from the law's time constant (docs/stop_rules.md,
// "Windows in time constants"): tau = 1 / lambda seconds, tau_frames = rate_hz / lambda frames.
struct StopWindows {
  double gain = 0;        // the lambda the time constant is taken from
  double tau_s = 0;       // 1 / lambda
  double tau_frames = 0;  // tau_s / frame period
  int settle = 0;         // 0 = rule off
  int no_progress = 0;    // 0 = rule off; also the chatter window
  int trend = 0;  // kTrendTau, kCauseTau in frames
  int cause = 0;
};
// gain: the law's lambda (LawGain: ServoLaw::TimeConstantGain, or servo.moments.gain).
StopWindows MakeStopWindows(const StopConfig& c, double gain, double frame_period_s);
nlohmann::json ToJson(const StopWindows& w);

class StopPolicy {
 public:
  StopPolicy(const ServoConfig& servo, const StopWindows& windows);
  // nullopt: the run goes on.
  std::optional<StopVerdict> Check(const FrameFacts& f);
  // The verdict when servo.max_iterations frames ran without a stop.
  StopVerdict OutOfIterations() const;

  // |e| of every frame checked so far (the failure classifier reads the trend).
  const std::vector<double>& errors() const { return errors_; }
  // The frames (indices into errors()) where the law reported an error jump.
  const std::vector<int>& jumps() const { return jumps_; }
  const StopWindows& windows() const { return w_; }

 private:
  bool Settled() const;
  bool NoProgress() const;
  bool Chatter() const;
  bool Grown() const;

  ServoConfig servo_;
  StopWindows w_;
  std::vector<double> errors_;
  std::vector<Eigen::Isometry3d> poses_;
  std::vector<int> jumps_;
  int limit_run_ = 0, growing_ = 0;
  int since_ = 0;  // the settle and no-progress windows start here: the last error jump
};

}  // namespace pmvs
