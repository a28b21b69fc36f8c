// The robot models (src/robot/robot_list.inc, docs/robot_models.md) on the real scene: every
// registered model places the camera and renders the same image as the gantry at the same pose
// (the robot is never in view). Their motion is tested without GL in
// tests/unit/robot_motion_test.cc.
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
