#include "loop/failure_cause.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace pmvs {
namespace {

std::vector<double> Finite(const std::vector<double>& v, size_t from) {
  std::vector<double> out;
  for (size_t i = from; i < v.size(); ++i)
    if (std::isfinite(v[i])) out.push_back(v[i]);
  return out;
}

std::string Fmt(const char* f, double x) {
  char buf[96];
  std::snprintf(buf, sizeof buf, f, x);
  return buf;
}

// The robot's share of a failed run: evidence over the last kCauseWindow frames that the camera
// did not move as commanded. Empty when the robot tracked.
std::string RobotEvidence(const RobotTrace& r) {
  const size_t n = r.tracking_error.size();
  const size_t from = n > kCauseWindow ? n - kCauseWindow : 0;
  int limit = 0, saturated = 0;
  std::vector<double> judged;  // tracking errors of the frames that commanded a real motion
  for (size_t i = from; i < n; ++i) {
    limit += r.joint_limit[i];
    saturated += r.velocity_scale[i] < 0.999;
    if (r.commanded_speed[i] >= kJudgedSpeed) judged.push_back(r.tracking_error[i]);
  }
  const std::vector<double> s = Finite(r.sigma_min, from);
  const double tracking = FiniteMedian(judged);
  if (limit > 0) return std::to_string(limit) + " of the last frames held at a joint limit";
  if (!s.empty() && *std::min_element(s.begin(), s.end()) < kWristSingular)
    return Fmt("wrist singularity (Jacobian sigma_min %.3g)", *std::min_element(s.begin(), s.end()));
  if (std::isfinite(tracking) && tracking > kTrackingLost) {
    return Fmt("tracking lost (median twist error %.3g)", tracking) +
           (saturated > 0 ? " with joint-velocity saturation" : "");
  }
  return "";
}

}  // namespace

double FiniteMedian(const std::vector<double>& v) {
  std::vector<double> f = Finite(v, 0);
  if (f.empty()) return NAN;
  std::nth_element(f.begin(), f.begin() + f.size() / 2, f.end());
  return f[f.size() / 2];
}

double FiniteMax(const std::vector<double>& v) {
  std::vector<double> f = Finite(v, 0);
  return f.empty() ? NAN : *std::max_element(f.begin(), f.end());
}

FailureCause ClassifyFailure(const StopVerdict& verdict, const std::vector<double>& errors,
                             const RobotTrace& robot) {
  FailureCause c{"law", verdict.rule, verdict.message};
  switch (verdict.status) {
    case RunStatus::kConverged:
    case RunStatus::kSettled: c.cause = "none"; return c;
    case RunStatus::kInterrupted: c.cause = "interrupted"; return c;
    case RunStatus::kTargetLost:
    case RunStatus::kBorder:
    case RunStatus::kPlaneCrossed: c.cause = "view"; return c;
    case RunStatus::kJointLimit: c.cause = "robot"; return c;
    case RunStatus::kLawError: return c;  // the law's own failure, whatever the robot did
    default: break;
  }
  const std::string robot_evidence = RobotEvidence(robot);
  if (!robot_evidence.empty()) {
    c.cause = "robot";
    c.detail = robot_evidence + "; " + verdict.message;
    return c;
  }
  if (verdict.status == RunStatus::kMaxIterations && errors.size() > kTrendWindow) {
    const double now = errors.back(), before = errors[errors.size() - 1 - kTrendWindow];
    if (now < (1 - kStillConverging) * before) {
      c.cause = "budget";
      c.detail = Fmt("still converging: |e| fell from %.3g", before) +
                 Fmt(" to %.3g over the last ", now) + std::to_string(kTrendWindow) + " frames";
    }
  }
  return c;
}

nlohmann::json ToJson(const FailureCause& c) {
  return {{"cause", c.cause}, {"rule", c.rule}, {"detail", c.detail}};
}

}  // namespace pmvs
