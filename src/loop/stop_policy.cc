#include "loop/stop_policy.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/pose.h"

namespace pmvs {
namespace {

double Mean(std::vector<double>::const_iterator a, std::vector<double>::const_iterator b) {
  return std::accumulate(a, b, 0.0) / static_cast<double>(b - a);
}

std::string Num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}

int Frames(double taus, double tau_frames) {
  return taus > 0 ? std::max(2, static_cast<int>(std::lround(taus * tau_frames))) : 0;
}

}  // namespace

StopWindows MakeStopWindows(const StopConfig& c, double gain, double frame_period_s) {
  StopWindows w;
  w.gain = gain;
  w.tau_s = 1 / gain;
  w.tau_frames = w.tau_s / frame_period_s;
  w.settle = c.settle_frames ? *c.settle_frames : Frames(c.settle_tau, w.tau_frames);
  w.no_progress =
      c.no_progress_frames ? *c.no_progress_frames : Frames(c.no_progress_tau, w.tau_frames);
  w.trend = Frames(kTrendTau, w.tau_frames);
  w.cause = Frames(kCauseTau, w.tau_frames);
  return w;
}

nlohmann::json ToJson(const StopWindows& w) {
  return {{"gain", w.gain},         {"tau_s", w.tau_s},
          {"tau_frames", w.tau_frames}, {"settle_frames", w.settle},
          {"no_progress_frames", w.no_progress}, {"trend_frames", w.trend},
          {"cause_frames", w.cause}};
}

StopPolicy::StopPolicy(const ServoConfig& servo, const StopWindows& windows)
    : servo_(servo), w_(windows) {}

// The error "stopped decreasing": the mean |e| of the window's second half is not below
// (1 - settle_fraction) times the mean of its first half. Halves, not end points, so that the
// frame-to-frame jitter of an image-noise floor does not decide it. "At rest": the camera's net
// motion over the window (translation in m plus rotation in rad) is below settle_motion; image
// noise makes the camera jitter, not travel.
bool StopPolicy::Settled() const {
  const StopConfig& c = servo_.stop;
  const int w = w_.settle, n = static_cast<int>(errors_.size());
  if (w < 2 || n - since_ <= w) return false;
  const auto begin = errors_.end() - w, mid = begin + w / 2;
  if (!(Mean(mid, errors_.end()) > (1 - c.settle_fraction) * Mean(begin, mid))) return false;
  const Vector6d net = LogTwist(poses_[n - 1 - w].inverse() * poses_.back());
  return net.norm() < c.settle_motion;
}

// Chatter: at least chatter_jumps error jumps within the no-progress window, and no progress
// across them: the smallest |e| of the window is not progress_fraction below the smallest before
// it, counted from the start of the run. Each jump restarts the no-progress window, so a feature
// that keeps changing branch would never be judged; across the jumps it is. A run that changes
// branch a few times and then converges has made progress across them, and goes on.
bool StopPolicy::Chatter() const {
  const int k = servo_.stop.chatter_jumps, w = w_.no_progress, n = static_cast<int>(errors_.size());
  if (k < 1 || w < 1 || n <= w || static_cast<int>(jumps_.size()) < k) return false;
  if (jumps_[jumps_.size() - k] < n - w) return false;
  const double before = *std::min_element(errors_.begin(), errors_.end() - w);
  const double recent = *std::min_element(errors_.end() - w, errors_.end());
  return !(recent < (1 - servo_.stop.progress_fraction) * before);
}

// The smallest |e| of the no-progress window's frames is not below (1 - progress_fraction)
// times the smallest before them, since the last error jump.
bool StopPolicy::NoProgress() const {
  const StopConfig& c = servo_.stop;
  const int w = w_.no_progress, n = static_cast<int>(errors_.size());
  if (w < 1 || n - since_ <= w) return false;
  const double before = *std::min_element(errors_.begin() + since_, errors_.end() - w);
  const double recent = *std::min_element(errors_.end() - w, errors_.end());
  return !(recent < (1 - c.progress_fraction) * before);
}

bool StopPolicy::Grown() const {
  const StopConfig& c = servo_.stop;
  if (c.growth_frames > 0 && growing_ >= c.growth_frames) return true;
  return c.growth_factor > 0 && errors_.back() > c.growth_factor * errors_.front() + 1e-12;
}

std::optional<StopVerdict> StopPolicy::Check(const FrameFacts& f) {
  const ServoCommand& cmd = *f.cmd;
  auto stop = [&](RunStatus s, const char* rule, std::string msg) {
    return StopVerdict{s, rule, msg.empty() ? cmd.message : msg};
  };
  if (f.interrupted) return stop(RunStatus::kInterrupted, "signal", "interrupted by a signal");
  switch (cmd.status) {
    case LawStatus::kTargetLost: return stop(RunStatus::kTargetLost, "law", "");
    case LawStatus::kSingular: return stop(RunStatus::kSingular, "law", "");
    case LawStatus::kNonFinite: return stop(RunStatus::kNonFinite, "law", "");
    case LawStatus::kError: return stop(RunStatus::kLawError, "law", "");
    case LawStatus::kOk: break;
  }
  if (!cmd.v.allFinite()) return stop(RunStatus::kNonFinite, "law", "non-finite camera twist");
  if (f.border_touch && servo_.border.policy == BorderPolicy::kStop) {
    return stop(RunStatus::kBorder, "border",
                "the target touches the image border (constant-border assumption broken)");
  }
  if (f.plane_distance_m < servo_.stop.min_plane_distance_m) {
    return stop(RunStatus::kPlaneCrossed, "plane",
                "the camera is " + Num(f.plane_distance_m) + " m from the target plane");
  }
  if (cmd.error_norm < cmd.tolerance && f.speed < servo_.still_velocity) {
    return stop(RunStatus::kConverged, "tolerance", "");
  }
  limit_run_ = f.joint_limit ? limit_run_ + 1 : 0;
  if (limit_run_ >= servo_.stop.joint_limit_frames) {
    return stop(RunStatus::kJointLimit, "joint_limit", "a joint reached its position limit");
  }
  growing_ = !errors_.empty() && cmd.error_norm > errors_.back() ? growing_ + 1 : 0;
  errors_.push_back(cmd.error_norm);
  poses_.push_back(f.camera_pose);
  if (cmd.error_jump) {
    since_ = static_cast<int>(errors_.size()) - 1;
    jumps_.push_back(since_);
  }
  if (Settled()) {
    return stop(RunStatus::kSettled, "settle",
                "|e| = " + Num(cmd.error_norm) + " stopped decreasing with the camera at rest");
  }
  if (Chatter()) {
    return stop(RunStatus::kStalled, "branch_chatter",
                std::to_string(servo_.stop.chatter_jumps) + " or more error jumps within " +
                    std::to_string(w_.no_progress) +
                    " frames without progress across them: a feature keeps changing branch (|e| = " +
                    Num(cmd.error_norm) + ")");
  }
  if (NoProgress()) {
    return stop(RunStatus::kStalled, "no_progress",
                "no progress of |e| over " + std::to_string(w_.no_progress) + " frames (" +
                    Num(w_.no_progress / w_.tau_frames) + " tau; |e| = " + Num(cmd.error_norm) +
                    ")");
  }
  if (Grown()) {
    return stop(RunStatus::kDiverged, "growth",
                "feature error grew for " + std::to_string(growing_) + " frames");
  }
  return std::nullopt;
}

StopVerdict StopPolicy::OutOfIterations() const {
  return {RunStatus::kMaxIterations, "max_iterations",
          std::to_string(servo_.max_iterations) + " iterations without converging"};
}

}  // namespace pmvs
