// How the robot models move the camera, without rendering (src/robot/robot_model.h): the scene is
// loaded and the model made exactly as a run makes them, and only the renderer is left out.
// free_camera moves by the exponential map of the held twist; the gantry's twist tracking is
// measured on its real path (mj_step with mjcb_control mapping the twist through the site
// Jacobian every physics step), small when nothing binds and equal to the joint-velocity
// scaling when a limit does.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/pose.h"
#include "plant/mujoco_plant.h"
#include "robot/robot_model.h"
#include "robot/scene_loader.h"
#include "scenario/scenario.h"
#include "scenario/scenario_poses.h"

namespace pmvs {
namespace {

struct Rig {
  Scene scene;
  std::unique_ptr<RobotModel> robot;
};

Rig MakeRig(const std::string& model, std::vector<std::string> sets = {}) {
  sets.push_back("robot.model=" + model);
  const Scenario s = LoadDefaultScenario(sets);
  const RobotModelInfo& info = FindRobotModel(model);
  SceneOptions so;
  so.scene_path = s.scene;
  so.texture_path = s.texture;
  so.robot_mjcf = info.mjcf;
  Rig r;
  r.scene = LoadScene(so);
  r.scene.model->opt.timestep = s.physics.timestep;
  r.robot = info.make(r.scene.model.get(), r.scene.data.get(), r.scene.site_id, s.robot, s.physics);
  r.robot->Place(BodyToCvTarget(TargetWorldPose(s)) * DesiredTargetPose(s).inverse());
  return r;
}

Vector6d SomeTwist() { return (Vector6d() << 0.03, -0.02, 0.02, 0.1, -0.08, 0.15).finished(); }

TEST(RobotMotion, FreeCameraMovesByTheExponentialMapOfTheHeldTwist) {
  Rig r = MakeRig("free_camera");
  const Eigen::Isometry3d T0 = r.robot->CameraPose();
  const double dt = 1.0 / 30;
  double worst = 0;
  for (int i = 0; i < 30; ++i) {
    const FrameMotion f = r.robot->Move(SomeTwist(), dt);
    worst = std::max(worst, f.tracking_error);
    EXPECT_FALSE(f.joint_limit);
  }
  const Eigen::Isometry3d expected = T0 * ExpTwist(SomeTwist(), 30 * dt);
  const Eigen::Isometry3d T = r.robot->CameraPose();
  EXPECT_LT((T.translation() - expected.translation()).norm(), 1e-9);
  EXPECT_LT(ThetaU(T.linear().transpose() * expected.linear()).norm(), 1e-9);
  EXPECT_LT(worst, 1e-9);
  EXPECT_NEAR(r.scene.data->time, 1.0, 1e-12);
  EXPECT_TRUE(r.robot->JointPositions().array().isNaN().all());
}

// robot.max_linear_speed / max_angular_speed: the whole twist is divided by its worst ratio
// |v_i| / limit, as vpRobot::saturateVelocities does, so the camera moves by the exponential map
// of the scaled twist and the tracking error is 1 - 1/ratio. Twists within the limits are held
// as they are; the gantry refuses the keys.
TEST(RobotMotion, FreeCameraSaturatesTheTwistAsViSPsSimulatorDoes) {
  Rig r = MakeRig("free_camera", {"robot.max_linear_speed=0.2", "robot.max_angular_speed=0.7"});
  const Vector6d v = (Vector6d() << 0.1, -1.0, 0.3, 0.35, 0.7, -1.4).finished();  // ratio 5
  const double dt = 1.0 / 25;
  const Eigen::Isometry3d T0 = r.robot->CameraPose();
  const FrameMotion f = r.robot->Move(v, dt);
  const Eigen::Isometry3d expected = T0 * ExpTwist(v / 5, dt);
  const Eigen::Isometry3d T = r.robot->CameraPose();
  EXPECT_LT((T.translation() - expected.translation()).norm(), 1e-12);
  EXPECT_LT(ThetaU(T.linear().transpose() * expected.linear()).norm(), 1e-12);
  EXPECT_NEAR(f.tracking_error, 0.8, 1e-9);
  const Eigen::Isometry3d T1 = r.robot->CameraPose();
  EXPECT_LT(r.robot->Move(SomeTwist(), dt).tracking_error, 1e-9);  // within the limits
  EXPECT_LT((r.robot->CameraPose().translation() -
             (T1 * ExpTwist(SomeTwist(), dt)).translation()).norm(), 1e-12);
  EXPECT_THROW(MakeRig("gantry", {"robot.max_linear_speed=0.2"}), InputError);
}

// 30 frames of one twist from rest. Median over frames 1..29 (frame 0 accelerates from rest).
TEST(RobotMotion, GantryTwistTrackingOnTheRealPhysicsPath) {
  for (const double limit : {0.0, 0.02}) {
    std::vector<std::string> sets;
    if (limit > 0) sets.push_back("robot.joint_velocity_limit=" + std::to_string(limit));
    Rig r = MakeRig("gantry", sets);
    std::vector<double> e;
    double scale = 1;
    for (int i = 0; i < 30; ++i) {
      const FrameMotion f = r.robot->Move(SomeTwist(), 1.0 / 30);
      if (i > 0) e.push_back(f.tracking_error);
      scale = f.velocity_scale;
    }
    std::sort(e.begin(), e.end());
    std::printf("[robot] gantry, joint velocity limit %g: tracking error median %.2e, max %.2e, "
                "velocity scale %.3f\n", limit, e[e.size() / 2], e.back(), scale);
    if (limit == 0) {
      EXPECT_LT(e.back(), 1e-3);
      EXPECT_EQ(scale, 1.0);
    } else {
      EXPECT_LT(scale, 0.5);
      EXPECT_NEAR(e[e.size() / 2], 1 - scale, 0.02);
    }
  }
}

// robot.servo_stiffness (docs/robot_models.md, "The servos' lag"): from rest, a held vz moves only
// the z slide, whose servo (force = s kv (ctrl - qdot), gravity compensated) Euler integrates as
// qdot_n = c (1 - r^n), r = 1 - h / tau, tau = M / (s kv), and the position with the new
// velocity: after n steps the slide has travelled c (n h - tau r (1 - r^n)). The camera pose that
// a frame renders and judges is the kinematics before the frame's last step (n = N - 1), so over
// the frame the camera falls short of the command by c tau, whatever h. A stiffness that Euler
// cannot integrate (kv h / M within a tenth of 2) is refused.
TEST(RobotMotion, GantryServoLagIsTheClosedFormOfItsTimeConstant) {
  const double c = 0.05;
  const Vector6d vz = (Vector6d() << 0, 0, c, 0, 0, 0).finished();
  for (const auto& [stiffness, timestep] :
       std::vector<std::pair<double, double>>{{1, 0.002}, {10, 0.0002}, {0.5, 0.002}}) {
    Rig r = MakeRig("gantry", {"robot.servo_stiffness=" + std::to_string(stiffness),
                               "physics.timestep=" + std::to_string(timestep)});
    const mjModel* m = r.scene.model.get();
    const int z = mj_name2id(m, mjOBJ_JOINT, "z"), act = mj_name2id(m, mjOBJ_ACTUATOR, "z");
    ASSERT_GE(z, 0);
    ASSERT_GE(act, 0);
    const double kv = m->actuator_gainprm[act * mjNGAIN];
    EXPECT_DOUBLE_EQ(kv, stiffness * 5000);  // models/gantry.xml's kv of z, scaled
    const double tau = m->dof_M0[m->jnt_dofadr[z]] / kv, h = m->opt.timestep;
    const int n = static_cast<int>(std::lround(1.0 / 30 / h));
    const double rr = 1 - h / tau;
    auto travel = [&](int k) { return c * (k * h - tau * rr * (1 - std::pow(rr, k))); };
    const double qz0 = r.robot->JointPositions()(2);
    const FrameMotion f = r.robot->Move(vz, 1.0 / 30);
    const double joint = qz0 - r.robot->JointPositions()(2);  // camera +z looks down: joint -z
    EXPECT_NEAR(joint, travel(n), 1e-3 * travel(n)) << "stiffness " << stiffness;
    const double camera = f.achieved(2) * n * h;
    EXPECT_NEAR(camera, travel(n - 1), 0.01 * travel(n - 1)) << "stiffness " << stiffness;
    EXPECT_NEAR(c * n * h - camera, c * tau, 0.03 * c * tau) << "stiffness " << stiffness;
  }
  try {
    MakeRig("gantry", {"robot.servo_stiffness=10"});
    ADD_FAILURE() << "a servo step kv h / M of 7.6 was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("robot.servo_stiffness: 10 with physics.timestep 0.002"),
              std::string::npos) << e.what();
  }
}

// Two gantries in one process, stepped alternately frame by frame, move exactly as each does
// alone: the control callback finds each world's held twist from the mjData it is called with.
TEST(RobotMotion, TwoWorldsSteppedAlternatelyMoveAsEachAlone) {
  const Vector6d va = SomeTwist(), vb = -0.5 * SomeTwist();
  auto alone = [](const Vector6d& v) {
    Rig r = MakeRig("gantry");
    std::vector<Eigen::Isometry3d> poses;
    for (int i = 0; i < 20; ++i) {
      r.robot->Move(v, 1.0 / 30);
      poses.push_back(r.robot->CameraPose());
    }
    return poses;
  };
  const std::vector<Eigen::Isometry3d> a_alone = alone(va), b_alone = alone(vb);
  Rig a = MakeRig("gantry"), b = MakeRig("gantry");
  for (int i = 0; i < 20; ++i) {
    a.robot->Move(va, 1.0 / 30);
    b.robot->Move(vb, 1.0 / 30);
    EXPECT_EQ((a.robot->CameraPose().matrix() - a_alone[i].matrix()).cwiseAbs().maxCoeff(), 0.0)
        << "frame " << i;
    EXPECT_EQ((b.robot->CameraPose().matrix() - b_alone[i].matrix()).cwiseAbs().maxCoeff(), 0.0)
        << "frame " << i;
  }
  EXPECT_GT((a_alone.back().translation() - b_alone.back().translation()).norm(), 0.01);
}

}  // namespace
}  // namespace pmvs
