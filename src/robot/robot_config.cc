#include "robot/robot_config.h"

#include "robot/robot_names.h"
#include "schema/fields.h"

namespace pmvs {

void Fields(FieldVisitor& v, PhysicsConfig& p) {
  v.Double("timestep", p.timestep, Positive());
  v.Bool("gravity_compensation", p.gravity_compensation);
}

void Fields(FieldVisitor& v, RobotConfig& r) {
  v.OneOf("model", r.model, RobotModelNames());
  v.Vector("joint_velocity_limit", r.joint_velocity_limit, Positive(), /*scalar_ok=*/true);
  v.Double("damping", r.damping, NonNegative());
  v.Double("servo_stiffness", r.servo_stiffness, Positive());
  v.Double("max_linear_speed", r.max_linear_speed, NonNegative());
  v.Double("max_angular_speed", r.max_angular_speed, NonNegative());
}

}  // namespace pmvs
