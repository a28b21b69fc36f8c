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

}  // namespace

StopPolicy::StopPolicy(const ServoConfig& servo, double frame_period_s)
    : servo_(servo), period_(frame_period_s) {}

// The error "stopped decreasing": the mean |e| of the window's second half is not below
// (1 - settle_fraction) times the mean of its first half. Halves, not end points, so that the
// frame-to-frame jitter of an image-noise floor does not decide it. "At rest": the camera's net
// motion over the window (translation in m plus rotation in rad) divided by the window's
// duration is below settle_velocity; image noise makes the camera jitter, not travel.
bool StopPolicy::Settled() const {
  const StopConfig& c = servo_.stop;
  const int w = c.settle_frames, n = static_cast<int>(errors_.size());
  if (w < 2 || n - since_ <= w) return false;
  const auto begin = errors_.end() - w, mid = begin + w / 2;
  if (!(Mean(mid, errors_.end()) > (1 - c.settle_fraction) * Mean(begin, mid))) return false;
  const Vector6d net = LogTwist(poses_[n - 1 - w].inverse() * poses_.back());
  return net.norm() / (w * period_) < c.settle_velocity;
}

// The smallest |e| of the last no_progress_frames frames is not below (1 - progress_fraction)
// times the smallest before them, since the last error jump.
bool StopPolicy::NoProgress() const {
  const StopConfig& c = servo_.stop;
  const int w = c.no_progress_frames, n = static_cast<int>(errors_.size());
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
  if (f.border_touch && servo_.border.policy == "stop") {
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
  if (cmd.error_jump) since_ = static_cast<int>(errors_.size()) - 1;
  if (Settled()) {
    return stop(RunStatus::kSettled, "settle",
                "|e| = " + Num(cmd.error_norm) + " stopped decreasing with the camera at rest");
  }
  if (NoProgress()) {
    return stop(RunStatus::kStalled, "no_progress",
                "no progress of |e| over " + std::to_string(servo_.stop.no_progress_frames) +
                    " frames (|e| = " + Num(cmd.error_norm) + ")");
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
