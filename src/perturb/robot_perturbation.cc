// The robot side: a cap on every joint velocity (the actuators' ctrlrange, set once in the model)
// and a command rate below the camera's (the twist sent to the joints is held between updates).
#include <algorithm>
#include <cmath>

#include "perturb/perturbation.h"
#include "perturb/perturbed_world.h"
#include "perturb/perturbation_engine.h"
#include "core/error.h"
#include "perturb/perturbations.h"
#include "schema/fields.h"

namespace pmvs {

int CommandHoldFrames(const Perturbations& p, double rate_hz) {
  const auto& r = p.robot.control_rate_hz;
  if (!r) return 1;
  return std::max(1, static_cast<int>(std::lround(rate_hz / *r)));
}

namespace {

class CommandHold : public Perturbation {
 public:
  explicit CommandHold(int frames) : frames_(frames) {}
  void HoldCommand(Vector6d* v, int iteration) override {
    if (iteration % frames_ == 0 || !held_valid_) {
      held_ = *v;
      held_valid_ = true;
    }
    *v = held_;
  }

 private:
  int frames_ = 1;
  Vector6d held_ = Vector6d::Zero();
  bool held_valid_ = false;
};

}  // namespace

void RobotPerturbationFields(FieldVisitor& v, const std::string& name, RobotPerturbation& r) {
  v.Map(name, [&](FieldVisitor& m) {
    m.Double("joint_velocity_saturation", r.joint_velocity_saturation, Positive());
    m.Double("control_rate_hz", r.control_rate_hz, Positive());
  });
}

std::unique_ptr<Perturbation> MakeRobotPerturbation(const Perturbations& p,
                                                    const PerturbationContext& ctx,
                                                    PerturbedWorld* w) {
  if (const auto& sat = p.robot.joint_velocity_saturation) {
    RequireWorld(w, "robot.joint_velocity_saturation");
    mjModel* m = w->m;
    if (m->nu == 0) {
      throw InputError("perturbations.robot.joint_velocity_saturation: robot.model " +
                       ctx.robot_model + " has no joints to saturate");
    }
    for (int a = 0; a < m->nu; ++a) {
      m->actuator_ctrlrange[2 * a] = std::max(m->actuator_ctrlrange[2 * a], -*sat);
      m->actuator_ctrlrange[2 * a + 1] = std::min(m->actuator_ctrlrange[2 * a + 1], *sat);
    }
  }
  return std::make_unique<CommandHold>(CommandHoldFrames(p, ctx.rate_hz));
}

}  // namespace pmvs
