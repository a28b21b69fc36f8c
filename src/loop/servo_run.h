// One servo run, the product's main job: teach the desired image, start from the
// initial pose, then per camera frame render -> features -> law -> twist, held and mapped to the
// joints by mjcb_control over the physics steps until the next frame. Writes RUN_DIR/summary.json,
// log.csv and frames/ (README, "Outputs").
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/csv_log.h"
#include "loop/run_status.h"
#include "scenario/scenario.h"

namespace pmvs {
class FrameObserver;
}

namespace pmvs {

struct RunOptions {
  std::string out_dir;     // empty: scenario.output.dir
  bool progress = true;    // progress on stderr (a bar on a TTY, plain lines otherwise)
  bool write_frames = true;
  // Also render the scene camera "overview" (external view of the gantry) to
  // frames/overview_%05d.png, every output.frame_every frames (every frame when that is < 1),
  // for scripts/report.py's run.mp4.
  bool video = false;
  // SIGINT / SIGTERM end the run with status interrupted (loop/interrupt.h). pmvs.Session leaves
  // Python's handlers in place instead.
  bool handle_signals = true;
  // Keep log.csv's rows in memory too (RunResult::log), for pmvs.run.
  bool keep_log = false;
  // A run folder holds one run (docs/outputs.md): a folder that holds another run's outputs is
  // refused, unless force (`--force`) or the scenario's output.overwrite is set; then those
  // outputs (RunRecorder::kRunFiles) are removed first.
  bool force = false;
  // false: nothing is written (no folder, lock, images or summary.json); log.csv's rows are kept
  // in memory only (RunResult::log), as pmvs.Session does without out= (docs/python.md).
  bool write_files = true;
  // Render each frame's metric depth even when the law does not need it (pmvs.Session's
  // depth=True): ServoSession::depth().
  bool render_depth = false;
  // Called with every frame after the recorder (loop/frame_observer.h); not owned, and must
  // outlive the run.
  std::vector<FrameObserver*> observers;
};

struct RunResult {
  RunStatus status = RunStatus::kMaxIterations;
  bool success = false;  // arrived within the scenario's success tolerance (loop/arrival.h)
  int iterations = 0;
  nlohmann::json summary;  // what summary.json holds
  std::string out_dir;
  std::vector<CsvLog::TableColumn> log;  // log.csv's columns, with RunOptions::keep_log
};

// Throws InputError / SetupError for problems found before the run starts (nothing is written
// then); faults during the run end it with a status instead.
RunResult RunServo(const Scenario& scenario, const RunOptions& options);

}  // namespace pmvs
