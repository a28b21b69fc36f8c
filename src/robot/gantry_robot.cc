// robot.model: gantry (models/gantry.xml, docs/testbed.md). The camera twist is held over the
// frame and mapped to joint velocities at every physics step by mjcb_control
// (robot/control_callback.h: damped pseudo-inverse of the site Jacobian, position and velocity
// limits, gravity compensation); the velocity servos then track those joint velocities.
#include <cmath>
#include <cstdio>
#include <string>

#include "core/error.h"
#include "robot/control_callback.h"
#include "robot/inverse_kinematics.h"
#include "robot/robot_model.h"

namespace pmvs {
namespace {

class GantryRobot : public RobotModel {
 public:
  GantryRobot(mjModel* m, mjData* d, int site_id, const RobotConfig& robot,
              const PhysicsConfig& physics)
      : RobotModel(m, d, site_id) {
    // Joint-velocity limits: the velocity actuators' ctrlrange (robot/jacobian_mapping.h).
    for (int a = 0; a < m->nu && a < 6; ++a) {
      const double lim = robot.joint_velocity_limit(a);
      m->actuator_ctrlrange[2 * a] = -lim;
      m->actuator_ctrlrange[2 * a + 1] = lim;
    }
    ctl_.site_id = site_id;
    ctl_.gravity_compensation = physics.gravity_compensation;
    ctl_.mapping.max_damping = std::max(ctl_.mapping.max_damping, robot.damping);
  }

  void Place(const Eigen::Isometry3d& world_T_camera) override {
    PlaceCamera(m_, d_, site_id_, world_T_camera);
    mju_zero(d_->qvel, m_->nv);
    mju_zero(d_->ctrl, m_->nu);
    mj_forward(m_, d_);
  }

  FrameMotion Move(const Vector6d& v_c, double dt) override {
    if (!callback_) callback_ = std::make_unique<ScopedControlCallback>(d_, &ctl_);
    const Eigen::Isometry3d T0 = CameraPose();
    const int substeps = std::max(1, static_cast<int>(std::lround(dt / m_->opt.timestep)));
    ctl_.v_c = v_c;
    for (int k = 0; k < substeps; ++k) mj_step(m_, d_);
    ctl_.v_c.setZero();
    FrameMotion f = Measure(T0, v_c, substeps * m_->opt.timestep);
    f.joint_limit = ctl_.last.stopped_at_limit;
    f.sigma_min = ctl_.last.sigma_min;
    f.velocity_scale = ctl_.last.scale;
    return f;
  }

  double Speed() const override { return JointVelocities().norm(); }
  Vector6d JointPositions() const override { return Eigen::Map<const Vector6d>(d_->qpos); }
  Vector6d JointVelocities() const override { return Eigen::Map<const Vector6d>(d_->qvel); }

 private:
  ControlState ctl_;
  // Registered at the first Move: mjcb_control finds ctl_ from this world's mjData.
  std::unique_ptr<ScopedControlCallback> callback_;
};

// Scales the velocity servos' kv (force = kv (ctrl - qdot): gainprm[0] = kv, biasprm[2] = -kv) by
// robot.servo_stiffness, and checks that Euler can integrate each servo: the explicit step
// qdot += h kv (ctrl - qdot) / M multiplies the velocity error by 1 - kv h / M, which rings from
// kv h / M = 1 and grows without bound from 2; M is the joint's diagonal inertia at qpos0
// (armature included), so M / kv is the servo's time constant (docs/robot_models.md, "The servos'
// lag"). The wrist's inertia changes with its pose by a few percent, so the limit is kept at
// kMaxServoStep, a tenth below 2.
constexpr double kMaxServoStep = 1.8;

bool IsVelocityServo(const mjModel* m, int a) {
  const mjtNum* gain = m->actuator_gainprm + a * mjNGAIN;
  const mjtNum* bias = m->actuator_biasprm + a * mjNBIAS;
  return m->actuator_trntype[a] == mjTRN_JOINT && m->actuator_gaintype[a] == mjGAIN_FIXED &&
         m->actuator_biastype[a] == mjBIAS_AFFINE && bias[0] == 0 && bias[1] == 0 &&
         gain[0] > 0 && gain[0] == -bias[2] && m->actuator_gear[6 * a] == 1;
}

void ScaleServos(mjModel* m, const RobotConfig& robot) {
  double worst = 0;
  int worst_joint = -1;
  for (int a = 0; a < m->nu; ++a) {
    if (!IsVelocityServo(m, a)) continue;
    m->actuator_gainprm[a * mjNGAIN] *= robot.servo_stiffness;
    m->actuator_biasprm[a * mjNBIAS + 2] *= robot.servo_stiffness;
    const int joint = m->actuator_trnid[2 * a];
    const double step = m->actuator_gainprm[a * mjNGAIN] * m->opt.timestep /
                        m->dof_M0[m->jnt_dofadr[joint]];
    if (step > worst) worst = step, worst_joint = joint;
  }
  if (worst >= kMaxServoStep) {
    const char* name = mj_id2name(m, mjOBJ_JOINT, worst_joint);
    char buf[320];
    std::snprintf(buf, sizeof buf,
                  "robot.servo_stiffness: %g with physics.timestep %g makes joint %s's servo step "
                  "kv timestep / M = %.3g, which Euler cannot integrate (it needs < %g): set "
                  "physics.timestep below %.3g",
                  robot.servo_stiffness, m->opt.timestep, name ? name : "(unnamed)", worst,
                  kMaxServoStep, kMaxServoStep * m->opt.timestep / worst);
    throw InputError(buf);
  }
}

}  // namespace

std::unique_ptr<RobotModel> MakeGantryRobot(mjModel* m, mjData* d, int site_id,
                                            const RobotConfig& robot, const PhysicsConfig& physics) {
  if (m->nq < 6 || m->nv < 6) {
    throw InputError("robot.model gantry: the scene's robot has " + std::to_string(m->nq) +
                     " joint coordinates, the gantry needs 6");
  }
  if (robot.max_linear_speed > 0 || robot.max_angular_speed > 0) {
    throw InputError("robot.max_linear_speed, robot.max_angular_speed: robot.model gantry has no "
                     "twist saturation (its joints have robot.joint_velocity_limit); use "
                     "free_camera");
  }
  ScaleServos(m, robot);
  return std::make_unique<GantryRobot>(m, d, site_id, robot, physics);
}

}  // namespace pmvs
