#include "robot/control_callback.h"

#include "core/error.h"
#include "robot/actuation.h"

namespace pmvs {
namespace {

ControlState* g_state = nullptr;

void ServoControl(const mjModel* m, mjData* d) {
  ControlState* s = g_state;
  if (!s) return;
  if (s->gravity_compensation) mju_copy(d->qfrc_applied, d->qfrc_bias, m->nv);
  s->last = MapCameraTwist(m, d, s->site_id, s->v_c, s->mapping);
  // Never send NaN to the actuators: a non-finite mapping becomes a stop.
  if (!s->last.qdot.allFinite()) s->last.qdot.setZero();
  SetJointVelocityCommand(m, d, s->last.qdot);
  ++s->steps;
  if (s->last.stopped_at_limit) ++s->limit_steps;
}

}  // namespace

ScopedControlCallback::ScopedControlCallback(ControlState* state) {
  if (g_state || mjcb_control) throw SetupError("a MuJoCo control callback is already installed");
  g_state = state;
  mjcb_control = &ServoControl;
}

ScopedControlCallback::~ScopedControlCallback() {
  mjcb_control = nullptr;
  g_state = nullptr;
}

}  // namespace pmvs
