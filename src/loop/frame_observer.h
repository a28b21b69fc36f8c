// What a servo run publishes, frame by frame (docs/architecture.md, "Observers"): the taught view,
// then each observed camera frame (the law's input image, its depth when rendered, the law's
// command, the log row's facts and the camera pose), then the end. The recorder (log.csv's images,
// frames/, desired_depth.png) is one observer; a caller adds its own through
// RunOptions::observers, so that a new consumer of frames (a viewer, a writer) does not edit
// ServoSession. Observers run on ServoSession's thread, in the order given, the recorder first.
#pragma once
#include <Eigen/Geometry>

#include "control/servo_law.h"
#include "core/image.h"
#include "loop/run_log.h"

namespace pmvs {

struct ObservedFrame {
  int iteration = 0;
  double t = 0;                           // simulated time, s
  const GrayImage* image = nullptr;       // the law's input, gray 0..255, after the sensor model
  const DepthImage* depth = nullptr;      // metres (docs/domain.md, "Depth"); null when not rendered
  const ServoCommand* command = nullptr;  // s, s*, e and the twist (zero on a stopping frame)
  const FrameRecord* record = nullptr;    // the pose error, joints, border and limit facts
  Eigen::Isometry3d camera_pose = Eigen::Isometry3d::Identity();  // world_T_camera
  bool stopping = false;                  // a stop rule ended the run at this frame
};

class FrameObserver {
 public:
  virtual ~FrameObserver() = default;
  // The desired view as the law was taught it, and its depth when rendered.
  virtual void Taught(const GrayImage& desired, const DepthImage* depth) {}
  // Each camera frame, once the law and the stop policy have seen it.
  virtual void Observed(const ObservedFrame& frame) {}
  // The run ended: its last image, before summary.json is written.
  virtual void Ended(const GrayImage& last_image) {}
};

}  // namespace pmvs
