#include "loop/run_status.h"

namespace pmvs {

const char* RunStatusName(RunStatus s) {
  switch (s) {
    case RunStatus::kConverged: return "converged";
    case RunStatus::kMaxIterations: return "max_iterations";
    case RunStatus::kTargetLost: return "target_lost";
    case RunStatus::kDiverged: return "diverged";
    case RunStatus::kInterrupted: return "interrupted";
    case RunStatus::kSingular: return "singular";
    case RunStatus::kNonFinite: return "non_finite";
    case RunStatus::kJointLimit: return "joint_limit";
    case RunStatus::kBorder: return "border";
  }
  return "unknown";
}

}  // namespace pmvs
