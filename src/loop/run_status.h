// How a servo run ends (README, "Errors and statuses").
#pragma once
#include <string>

namespace pmvs {

enum class RunStatus {
  kConverged,      // |s - s*| < servo.tolerance and the camera nearly still
  kMaxIterations,  // servo.max_iterations frames without converging
  kTargetLost,     // m00 < servo.lost_m00_fraction * m00*
  kDiverged,       // the error grew for servo.divergence_frames frames, or beyond 5x its start
  kInterrupted,    // SIGINT or SIGTERM
  kSingular,       // the interaction matrix lost rank (condition number logged)
  kNonFinite,      // NaN or Inf in features, matrix or twist (never sent to the joints)
  kJointLimit,     // a joint reached a position limit and the law pushed it further
  kBorder,         // the target touched the image border and servo.border.policy is "stop"
};

const char* RunStatusName(RunStatus s);

}  // namespace pmvs
