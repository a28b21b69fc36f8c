// log.csv: one row per camera frame (README, "Outputs"): t, s, s*, e, v_c, q, q_dot, the camera
// pose relative to the desired one, and the per-frame diagnostics.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "control/servo_law.h"
#include "io/csv_log.h"
#include "loop/pose_error.h"

namespace pmvs {

struct FrameRecord {
  int iteration = 0;
  double t = 0;
  const ServoCommand* cmd = nullptr;
  Eigen::VectorXd q, qdot;  // 6 joint positions and velocities (measured)
  PoseError pose;
  bool border_touch = false;  // the target touches the image border (constant-border broken)
  bool joint_limit = false;   // a joint was held at a position limit on the way to this frame
  double tracking_error = NAN;  // of this frame's twist: robot/frame_motion.h FrameMotion
};

class RunLog {
 public:
  RunLog(const std::string& path, const std::vector<std::string>& feature_names,
         const std::vector<std::string>& diagnostic_names = {});
  void Write(const FrameRecord& r);
  void Close() { csv_->Close(); }
  void KeepRows() { csv_->KeepRows(); }
  const std::vector<CsvLog::TableColumn>& table() const { return csv_->table(); }

 private:
  int nfeat_, ndiag_;
  std::unique_ptr<CsvLog> csv_;
};

}  // namespace pmvs
