// The robot models (src/robot/robot_list.inc, docs/robot_models.md) on the real scene: every
// registered model places the camera and renders the same image as the gantry at the same pose
// (the robot is never in view). Their motion is tested without GL in
// tests/unit/robot_motion_test.cc.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/pose.h"
#include "plant/mujoco_plant.h"
#include "plant/servo_plant.h"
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

// The ray-cast plant (robot.model: raycast) renders the same target where MuJoCo does: at the
// desired pose and at a tilted one, the two gray images correlate (MuJoCo lights and shades the
// texture, the ray-cast plant shows it as it is) and their centroids agree to a fraction of a pixel.
TEST(RobotModels, TheRaycastPlantSeesTheTargetWhereMujocoDoes) {
  const std::vector<std::string> sets = {"camera.width=160", "camera.height=120",
                                         "texture=textures/natural.png",
                                         "initial.translation_m=[0.03,-0.02,0.1]",
                                         "initial.rotation_deg=[8,-6,20]"};
  for (bool initial : {false, true}) {
    GrayImage img[2];
    for (int i = 0; i < 2; ++i) {
      std::vector<std::string> s = sets;
      s.push_back(std::string("robot.model=") + (i ? "raycast" : "free_camera"));
      const Scenario sc = LoadDefaultScenario(s);
      std::unique_ptr<ServoPlant> p = MakeServoPlant(sc);
      p->PlaceCamera(p->world_T_target() *
                     (initial ? InitialTargetPose(sc) : DesiredTargetPose(sc)).inverse());
      img[i] = p->RenderGray();
    }
    const Eigen::ArrayXf a = Eigen::Map<const Eigen::ArrayXf>(img[0].data(), img[0].size());
    const Eigen::ArrayXf b = Eigen::Map<const Eigen::ArrayXf>(img[1].data(), img[1].size());
    const double corr = ((a - a.mean()) * (b - b.mean())).sum() /
                        std::sqrt((a - a.mean()).square().sum() * (b - b.mean()).square().sum());
    auto centroid = [](const GrayImage& I) {
      double m = 0, mu = 0, mv = 0;
      for (int v = 0; v < I.rows(); ++v)
        for (int u = 0; u < I.cols(); ++u) m += I(v, u), mu += u * I(v, u), mv += v * I(v, u);
      return Eigen::Vector2d(mu / m, mv / m);
    };
    const double shift = (centroid(img[0]) - centroid(img[1])).norm();
    std::printf("[robot] raycast vs MuJoCo (%s pose): correlation %.4f, centroid %.3f px apart\n",
                initial ? "initial" : "desired", corr, shift);
    EXPECT_GT(corr, 0.95);
    EXPECT_LT(shift, 0.5);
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
