#include "loop/run_log.h"

namespace pmvs {

RunLog::RunLog(const std::string& path, const std::vector<std::string>& names)
    : nfeat_(static_cast<int>(names.size())) {
  std::vector<CsvLog::Column> cols = {{"iteration"}, {"t"}};
  for (const std::string& n : names) cols.push_back({"s_" + n});
  for (const std::string& n : names) cols.push_back({"sstar_" + n});
  for (const std::string& n : names) cols.push_back({"e_" + n});
  for (const char* c : {"vx", "vy", "vz", "wx", "wy", "wz"}) cols.push_back({std::string("v_") + c});
  cols.push_back({"q", 6});
  cols.push_back({"qdot", 6});
  for (const char* c : {"tx_mm", "ty_mm", "tz_mm", "rx_deg", "ry_deg", "rz_deg"})
    cols.push_back({std::string("pose_") + c});
  for (const char* c : {"error_norm", "condition", "m00", "border_touch", "joint_limit",
                        "law_status", "phase", "tracking_error"})
    cols.push_back({c});
  csv_ = std::make_unique<CsvLog>(path, cols);
}

void RunLog::Write(const FrameRecord& r) {
  const ServoCommand& c = *r.cmd;
  auto fixed = [&](const Eigen::VectorXd& v) {
    Eigen::VectorXd out = Eigen::VectorXd::Constant(nfeat_, NAN);
    if (v.size() == nfeat_) out = v;
    return out;
  };
  CsvLog& l = *csv_;
  l.Add(r.iteration).Add(r.t).Add(fixed(c.s)).Add(fixed(c.s_star)).Add(fixed(c.e));
  l.Add(Eigen::VectorXd(c.v)).Add(r.q).Add(r.qdot);
  l.Add(Eigen::VectorXd(r.pose.translation_mm)).Add(Eigen::VectorXd(r.pose.rotation_deg));
  l.Add(c.error_norm).Add(c.condition).Add(c.m00).Add(r.border_touch ? 1 : 0)
      .Add(r.joint_limit ? 1 : 0).Add(LawStatusName(c.status)).Add(c.phase)
      .Add(r.tracking_error);
  l.EndRow();
}

}  // namespace pmvs
