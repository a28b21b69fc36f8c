// Everything a servo run writes while it runs (README, "Outputs"): desired/initial/final images,
// frames/ every output.frame_every frames (and the overview camera with --video), one log.csv
// row per frame, and the per-frame timings and robot facts that summary.json condenses.
#pragma once
#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "loop/failure_cause.h"
#include "loop/frame_observer.h"
#include "loop/run_log.h"
#include "loop/servo_run.h"
#include "plant/camera.h"
#include "robot/frame_motion.h"

namespace pmvs {

class RunRecorder : public FrameObserver {
 public:
  using Clock = std::chrono::steady_clock;

  // The files and folders a run owns in its output folder (README, "Outputs").
  static const char* const kRunFiles[9];
  // Checks that the output folder (and frames/) can be written and that none of kRunFiles, nor
  // run.log, nor an entry of frames/ or report/, is a symbolic link. A folder that holds any of
  // kRunFiles (frames/ when not empty) holds another run: refused, or with `overwrite` emptied of
  // them. Before anything slow, so that a bad folder fails at once. Returns dir.
  static std::string CheckOutput(const std::string& dir, const RunOptions& opt, bool overwrite);
  RunRecorder(const Scenario& sc, const RunOptions& opt, const std::string& dir,
              PlantCamera& camera);  // its overview, for --video
  // After teaching: desired.png, and the log.csv header for the law's features and diagnostics.
  void Taught(const GrayImage& desired, const std::vector<std::string>& feature_names,
              const std::vector<std::string>& diagnostic_names,
              const DepthImage* desired_depth = nullptr);
  // The images of frame `it` (the law's input), and its depth when rendered.
  void Images(int it, const GrayImage& image, const DepthImage* depth = nullptr);
  // As an observer of ServoSession (loop/frame_observer.h): each frame's images.
  void Observed(const ObservedFrame& f) override { Images(f.iteration, *f.image, f.depth); }
  // Whether the recorder writes depth frames (output.depth_frames with frames written): the
  // session then renders the depth of every frame and of the desired view.
  bool WantsDepth() const;
  // One log.csv row, and the robot's facts of the frame (rec.tracking_error etc.).
  void Row(const FrameRecord& rec, const FrameMotion* motion);
  // Wall-clock split of one frame: render, law, robot motion.
  void Timing(Clock::time_point t0, Clock::time_point t1, Clock::time_point t2,
              Clock::time_point t3);
  // Closes the log; final.png, final_diff.png.
  void Finish(const GrayImage& last_image);

  const RobotTrace& robot_trace() const { return trace_; }
  // log.csv's columns, when RunOptions::keep_log (empty otherwise).
  std::vector<CsvLog::TableColumn> LogTable() const {
    return log_ ? log_->table() : std::vector<CsvLog::TableColumn>();
  }
  int border_frames() const { return border_frames_; }
  nlohmann::json TimingJson() const;
  nlohmann::json TrackingJson() const;

 private:
  const Scenario& sc_;
  const RunOptions& opt_;
  std::string dir_;
  PlantCamera& camera_;
  GrayImage desired_;
  bool overview_ = false;
  int video_every_ = 1, border_frames_ = 0;
  std::unique_ptr<RunLog> log_;
  RobotTrace trace_;
  std::vector<double> t_render_, t_law_, t_robot_, t_iter_;
};

}  // namespace pmvs
