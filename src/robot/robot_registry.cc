#include "core/error.h"
#include "robot/camera_pose.h"
#include "robot/robot_model.h"

namespace pmvs {

#define PMVS_ROBOT(name, factory, mjcf, description)                              \
  std::unique_ptr<RobotModel> factory(mjModel* m, mjData* d, int site_id, \
                                      const RobotConfig& robot, const PhysicsConfig& physics);
#include "robot/robot_list.inc"
#undef PMVS_ROBOT

const std::vector<RobotModelInfo>& RobotModelRegistry() {
  static const std::vector<RobotModelInfo> registry = {
#define PMVS_ROBOT(name, factory, mjcf, description) {#name, &factory, mjcf, description},
#include "robot/robot_list.inc"
#undef PMVS_ROBOT
  };
  return registry;
}

std::vector<std::string> RobotModelNames() {
  std::vector<std::string> names;
  for (const RobotModelInfo& r : RobotModelRegistry()) names.push_back(r.name);
  names.push_back(kRaycastModel);
  return names;
}

const RobotModelInfo& FindRobotModel(const std::string& name) {
  std::string known;
  for (const RobotModelInfo& r : RobotModelRegistry()) {
    if (r.name == name) return r;
    known += (known.empty() ? "" : ", ") + r.name;
  }
  if (name == kRaycastModel) {
    throw InputError("robot.model: raycast has no MuJoCo world (it is the ray-cast plant, "
                     "plant/raycast_plant.h)");
  }
  throw InputError("robot.model: unknown robot model '" + name + "' (registered: " + known + ", " +
                   kRaycastModel + ")");
}

Eigen::Isometry3d RobotModel::CameraPose() const { return CameraPoseFromSite(d_, site_id_); }

FrameMotion RobotModel::Measure(const Eigen::Isometry3d& T0, const Vector6d& v_c,
                                double dt) const {
  FrameMotion f;
  f.achieved = LogTwist(T0.inverse() * CameraPose()) / dt;
  const double n = v_c.norm();
  if (n >= kTrackingFloor) f.tracking_error = (f.achieved - v_c).norm() / n;
  return f;
}

}  // namespace pmvs
