// The robot models (src/robot/robot_list.inc, docs/robot_models.md) on the real scene: every
// registered model places the camera and renders the same image as the gantry at the same pose
// (the robot is never in view); free_camera moves exactly by the exponential map of the held
// twist; the gantry's twist tracking, measured on its real mj_step + mjcb_control path, is small
// and shows the joint-velocity limit when one binds.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/pose.h"
#include "loop/servo_world.h"
#include "scenario/scenario.h"
#include "scenario/scenario_poses.h"

namespace pmvs {
namespace {

std::unique_ptr<ServoWorld> World(const std::string& model, std::vector<std::string> sets = {}) {
  sets.insert(sets.end(), {"camera.width=160", "camera.height=120", "robot.model=" + model});
  return CreateServoWorld(LoadDefaultScenario(sets));
}

Eigen::Isometry3d DesiredCamera(const ServoWorld& w) {
  return w.world_T_target * DesiredTargetPose(LoadDefaultScenario()).inverse();
}

TEST(RobotModels, EveryModelRendersTheGantrysImageAtTheSamePose) {
  auto gantry = World("gantry");
  gantry->PlaceCamera(DesiredCamera(*gantry));
  const GrayImage ref = gantry->RenderGray();
  ASSERT_GT(ref.sum(), 0);
  for (const RobotModelInfo& info : RobotModelRegistry()) {
    auto w = World(info.name);
    w->PlaceCamera(DesiredCamera(*w));
    EXPECT_LT((w->CameraPose().translation() - DesiredCamera(*w).translation()).norm(), 1e-6)
        << info.name;
    const GrayImage img = w->RenderGray();
    const float diff = (img - ref).abs().maxCoeff();
    std::printf("[robot] %-12s largest difference from the gantry's image: %g gray levels\n",
                info.name.c_str(), diff);
    EXPECT_LE(diff, 1.0f) << info.name;
  }
}

TEST(RobotModels, FreeCameraMovesByTheExponentialMapOfTheHeldTwist) {
  auto w = World("free_camera");
  const Eigen::Isometry3d T0 = DesiredCamera(*w);
  w->PlaceCamera(T0);
  Vector6d v;
  v << 0.05, -0.03, 0.02, 0.3, -0.2, 0.5;
  const double dt = 1.0 / 30;
  double worst_tracking = 0;
  for (int i = 0; i < 30; ++i) {
    const FrameMotion f = w->robot->Move(v, dt);
    worst_tracking = std::max(worst_tracking, f.tracking_error);
    EXPECT_FALSE(f.joint_limit);
  }
  const Eigen::Isometry3d expected = T0 * ExpTwist(v, 30 * dt);
  EXPECT_LT((w->CameraPose().translation() - expected.translation()).norm(), 1e-9);
  EXPECT_LT(ThetaU(w->CameraPose().linear().transpose() * expected.linear()).norm(), 1e-9);
  EXPECT_LT(worst_tracking, 1e-9);
  EXPECT_NEAR(w->d()->time, 1.0, 1e-12);
  EXPECT_TRUE(w->robot->JointPositions().array().isNaN().all());
}

// The gantry tracks a moderate twist to well under 1 % (velocity-servo lag at each change of
// command); with every joint capped at 0.02 m/s or rad/s the mapping scales the twist down and
// the tracking error reports it (1 - scale).
TEST(RobotModels, GantryTwistTrackingOnTheRealPhysicsPath) {
  Vector6d v;
  v << 0.03, -0.02, 0.02, 0.1, -0.08, 0.15;
  for (const double limit : {0.0, 0.02}) {
    std::vector<std::string> sets;
    if (limit > 0) sets.push_back("robot.joint_velocity_limit=" + std::to_string(limit));
    auto w = World("gantry", sets);
    w->PlaceCamera(DesiredCamera(*w));
    std::vector<double> e;
    double scale = 1;
    for (int i = 0; i < 30; ++i) {
      const FrameMotion f = w->robot->Move(v, 1.0 / 30);
      if (i > 0) e.push_back(f.tracking_error);  // frame 0 starts from rest
      scale = f.velocity_scale;
    }
    std::sort(e.begin(), e.end());
    std::printf("[robot] gantry, joint velocity limit %g: tracking error median %.2e, max %.2e, "
                "velocity scale %.3f\n", limit, e[e.size() / 2], e.back(), scale);
    if (limit == 0) {
      EXPECT_LT(e.back(), 1e-2);
      EXPECT_EQ(scale, 1.0);
    } else {
      EXPECT_LT(scale, 0.5);
      EXPECT_NEAR(e[e.size() / 2], 1 - scale, 0.05);
    }
  }
}

TEST(RobotModels, UnknownModelIsAnInputErrorNamingTheKey) {
  try {
    World("crane");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("robot.model"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("free_camera"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pmvs
