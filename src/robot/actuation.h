// Stepping the gantry. Gravity is on in the model and compensated exactly: between mj_step1 (which
// computes qfrc_bias = gravity + Coriolis at the current state) and mj_step2, qfrc_applied is set
// to qfrc_bias, so the velocity servos (force = kv (ctrl - qdot)) carry no load and track their
// commanded joint velocities without steady-state error. Needs the Euler integrator.
#pragma once
#include <functional>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

namespace pmvs {

// Called after mj_step1, when positions, Jacobians and velocities match the current state:
// the place to compute the command and write d->ctrl.
using ControlFn = std::function<void(const mjModel*, mjData*)>;

// One physics step with gravity compensation.
void StepCompensated(const mjModel* m, mjData* d, const ControlFn& control = nullptr);

// Writes dof velocities (size nv) into d->ctrl of the joint velocity actuators.
void SetJointVelocityCommand(const mjModel* m, mjData* d, const Eigen::VectorXd& qdot);

}  // namespace pmvs
