#include "loop/run_recorder.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "core/error.h"
#include "io/atomic_file.h"
#include "io/image_io.h"

namespace pmvs {
namespace {

double Ms(RunRecorder::Clock::time_point a, RunRecorder::Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

double Median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

GrayImage AbsDiff(const GrayImage& a, const GrayImage& b) { return (a - b).abs(); }

std::string FramePath(const std::string& dir, const char* stem, int i) {
  char name[64];
  std::snprintf(name, sizeof(name), "%s_%05d.png", stem, i);
  return dir + "/frames/" + name;
}

}  // namespace

const char* const RunRecorder::kRunFiles[] = {"log.csv",     "summary.json", "desired.png",
                                              "initial.png", "final.png",    "final_diff.png", "desired_depth.png",
                                              "frames",      "report"};

std::string RunRecorder::CheckOutput(const std::string& dir, const RunOptions& opt,
                                     bool overwrite) {
  namespace fs = std::filesystem;
  CheckWritableDir(dir);
  // Nothing a run writes may be a link to a file elsewhere (io/atomic_file.h); run.log is the
  // campaign's record of its worker (campaign_workers.cc).
  for (const char* name : kRunFiles) RefuseLink(dir + "/" + name);
  RefuseLink(dir + "/run.log");
  RefuseLinksIn(dir + "/frames");
  RefuseLinksIn(dir + "/report");
  const std::string summary = dir + "/summary.json";
  std::error_code ec;
  if (fs::is_directory(fs::symlink_status(summary, ec))) {
    throw InputError(summary + ": is a folder; a run writes its summary there (remove it, or "
                               "choose another --out)");
  }
  // A run folder holds one run: another run's files are not mixed with this one's.
  std::vector<std::string> found;
  for (const char* name : kRunFiles) {
    const std::string path = dir + "/" + name;
    if (!fs::exists(fs::symlink_status(path, ec))) continue;
    if (std::string(name) == "frames" && fs::is_directory(path, ec) && fs::is_empty(path, ec)) {
      continue;
    }
    found.push_back(name);
  }
  if (!found.empty() && !overwrite) {
    std::string names;
    for (const std::string& n : found) names += (names.empty() ? "" : ", ") + n;
    throw InputError(dir + ": holds the outputs of another run (" + names +
                     "); use --force (or output.overwrite: true) to replace them, or choose "
                     "another --out");
  }
  for (const std::string& name : found) {
    fs::remove_all(dir + "/" + name, ec);
    if (ec) throw InputError(dir + "/" + name + ": cannot remove it: " + ec.message());
  }
  if (opt.write_frames) CheckOwnDir(dir + "/frames");
  return dir;
}

RunRecorder::RunRecorder(const Scenario& sc, const RunOptions& opt, const std::string& dir,
                         PlantCamera& camera)
    : sc_(sc), opt_(opt), dir_(dir), camera_(camera) {
  // --video: the external view too, every frame_every frames (every frame when that is 0).
  if (opt_.video && opt_.write_frames) {
    overview_ = camera_.HasOverview();
    if (!overview_) {
      throw InputError("--video: the scene has no camera named \"overview\" (robot.model " +
                       sc.robot.model + ")");
    }
  }
  video_every_ = std::max(1, sc_.output.frame_every);
}

void RunRecorder::Taught(const GrayImage& desired, const std::vector<std::string>& names,
                         const std::vector<std::string>& diagnostics,
                         const DepthImage* desired_depth) {
  desired_ = desired;
  if (opt_.write_frames) WritePng(dir_ + "/desired.png", desired);
  if (WantsDepth() && desired_depth) WriteDepthPng(dir_ + "/desired_depth.png", *desired_depth);
  log_ = std::make_unique<RunLog>(opt_.write_files ? dir_ + "/log.csv" : "", names, diagnostics);
  if (opt_.keep_log) log_->KeepRows();
}

bool RunRecorder::WantsDepth() const { return opt_.write_frames && sc_.output.depth_frames; }

void RunRecorder::Images(int it, const GrayImage& img, const DepthImage* depth) {
  if (!opt_.write_frames) return;
  if (it == 0) WritePng(dir_ + "/initial.png", img);
  const bool video = overview_ && it % video_every_ == 0;
  if ((sc_.output.frame_every > 0 && it % sc_.output.frame_every == 0) || video) {
    WritePng(FramePath(dir_, "frame", it), img);
    if (sc_.output.save_diff) WritePng(FramePath(dir_, "diff", it), AbsDiff(img, desired_));
    if (WantsDepth() && depth) WriteDepthPng(FramePath(dir_, "depth", it), *depth);
  }
  if (video) {
    WritePng(FramePath(dir_, "overview", it), camera_.RenderOverview());
  }
}

void RunRecorder::Row(const FrameRecord& rec, const FrameMotion* motion) {
  border_frames_ += rec.border_touch;
  log_->Write(rec);
  if (!motion) return;
  trace_.tracking_error.push_back(motion->tracking_error);
  trace_.commanded_speed.push_back(rec.cmd ? rec.cmd->v.norm() : 0.0);
  trace_.sigma_min.push_back(motion->sigma_min);
  trace_.velocity_scale.push_back(motion->velocity_scale);
  trace_.joint_limit.push_back(motion->joint_limit);
}

void RunRecorder::Timing(Clock::time_point t0, Clock::time_point t1, Clock::time_point t2,
                         Clock::time_point t3) {
  t_render_.push_back(Ms(t0, t1));
  t_law_.push_back(Ms(t1, t2));
  t_robot_.push_back(Ms(t2, t3));
  t_iter_.push_back(Ms(t0, t3));
}

void RunRecorder::Finish(const GrayImage& last) {
  if (log_) log_->Close();
  if (!opt_.write_frames) return;
  WritePng(dir_ + "/final.png", last);
  WritePng(dir_ + "/final_diff.png", AbsDiff(last, desired_));
}

nlohmann::json RunRecorder::TimingJson() const {
  return {{"render_ms", Median(t_render_)}, {"features_ms", Median(t_law_)},
          {"control_ms", Median(t_robot_)}, {"iteration_ms", Median(t_iter_)},
          {"note", "medians; features_ms = law step (moments, features, pinv), "
                   "control_ms = the robot model's motion over the frame (physics steps with "
                   "the Jacobian mapping on the gantry)"}};
}

nlohmann::json RunRecorder::TrackingJson() const {
  const std::vector<double>& e = trace_.tracking_error;
  int judged = 0;
  for (double x : e) judged += std::isfinite(x);
  return {{"median", FiniteMedian(e)},
          {"max", FiniteMax(e)},
          {"frames", judged},
          {"note", "relative error |v_achieved - v_commanded| / |v_commanded| of the camera "
                   "twist over each frame (frames with |v| >= 1e-6)"}};
}

}  // namespace pmvs
