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
//   no_progress     the best |e| has not improved for no_progress_frames -> stalled
//   growth          the older heuristics (off by default)              -> diverged
//   max_iterations  the budget ran out                                 -> max_iterations
// The settle and no-progress windows count from the last frame where the law reported an error
// jump (a feature changed branch, ServoCommand::error_jump): errors on either side of it are not
// comparable.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "control/servo_law.h"
#include "loop/run_status.h"
#include "scenario/scenario.h"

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

class StopPolicy {
 public:
  // frame_period_s: the time between two frames (1 / camera.rate_hz).
  StopPolicy(const ServoConfig& servo, double frame_period_s);
  // nullopt: the run goes on.
  std::optional<StopVerdict> Check(const FrameFacts& f);
  // The verdict when servo.max_iterations frames ran without a stop.
  StopVerdict OutOfIterations() const;

  // |e| of every frame checked so far (the failure classifier reads the trend).
  const std::vector<double>& errors() const { return errors_; }

 private:
  bool Settled() const;
  bool NoProgress() const;
  bool Grown() const;

  ServoConfig servo_;
  double period_;
  std::vector<double> errors_;
  std::vector<Eigen::Isometry3d> poses_;
  int limit_run_ = 0, growing_ = 0;
  int since_ = 0;  // the settle and no-progress windows start here: the last error jump
};

}  // namespace pmvs
