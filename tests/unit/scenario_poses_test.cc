// The pose convention of scenarios/README.md: desired pose parallel at Z*, initial pose
// (R(dR) R*, t* + dT), and where the paper's initial poses put the target in the image.
#include "scenario/scenario_poses.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/pose.h"
#include "plant/servo_plant.h"
#include "scenario/scenario.h"
#include "test_support.h"

namespace pmvs {
namespace {

double Rad(double deg) { return deg * M_PI / 180.0; }

Scenario WithPose(const std::string& sets_dt, const std::string& sets_dr, double desired_deg) {
  return ParseScenario("", "x.yaml",
                       {"initial.translation_m=" + sets_dt, "initial.rotation_deg=" + sets_dr,
                        "desired.rotation_deg=" + std::to_string(desired_deg)});
}

TEST(ScenarioPosesTest, DesiredIsParallelAtZStar) {
  Scenario s = WithPose("[0,0,0]", "[0,0,0]", 0);
  Eigen::Isometry3d T = DesiredTargetPose(s);
  EXPECT_TRUE(T.linear().isIdentity(1e-12));
  EXPECT_TRUE(T.translation().isApprox(Eigen::Vector3d(0, 0, 0.8)));
}

TEST(ScenarioPosesTest, DesiredRotationIsAboutTheOpticalAxis) {
  Scenario s = WithPose("[0,0,0]", "[0,0,0]", 10);
  Eigen::Isometry3d T = DesiredTargetPose(s);
  EXPECT_TRUE(T.linear().isApprox(RotationXYZ(0, 0, Rad(10))));
  EXPECT_TRUE(T.translation().isApprox(Eigen::Vector3d(0, 0, 0.8)));
  // The target's x axis (texture columns) turns by +10 deg in the image plane.
  Eigen::Vector3d x = T.linear().col(0);
  EXPECT_NEAR(std::atan2(x.y(), x.x()), Rad(10), 1e-12);
}

TEST(ScenarioPosesTest, PureDepthOffsetStaysOnAxis) {
  Scenario s = WithPose("[0,0,0.7]", "[0,0,0]", 0);
  Eigen::Isometry3d T = InitialTargetPose(s);
  EXPECT_TRUE(T.linear().isIdentity(1e-12));
  EXPECT_TRUE(T.translation().isApprox(Eigen::Vector3d(0, 0, 0.8 + 0.7)));
}

TEST(ScenarioPosesTest, InitialComposesRotationBeforeDesired) {
  Scenario s = WithPose("[0.1,0.1,0.7]", "[20,20,30]", 10);
  Eigen::Isometry3d T = InitialTargetPose(s);
  Eigen::Matrix3d expected = RotationXYZ(Rad(20), Rad(20), Rad(30)) * RotationXYZ(0, 0, Rad(10));
  EXPECT_TRUE(T.linear().isApprox(expected, 1e-12));
  EXPECT_TRUE(T.translation().isApprox(Eigen::Vector3d(0.1, 0.1, 1.5)));
}

// The camera world poses are where the plants put the camera: the CV target frame (the MJCF body
// flipped, BodyToCvTarget) composed with the inverse of camera_T_target. Checked against the
// ray-cast plant's world_T_target, as the servo session composes it, with the target turned over.
TEST(ScenarioPosesTest, CameraWorldPosesAreWhereThePlantPutsTheCamera) {
  Scenario s = ParseScenario(
      "", "x.yaml",
      {"target.pose.position_m=[0.2, -0.1, 0.05]", "target.pose.rotation_deg=[180, 0, 15]",
       "initial.translation_m=[0.1, 0.1, 0.7]", "initial.rotation_deg=[20, 20, 30]",
       "robot.model=raycast", "camera.width=64", "camera.height=48"});
  const Eigen::Isometry3d world_T_body = TargetWorldPose(s);
  EXPECT_TRUE(world_T_body.translation().isApprox(Eigen::Vector3d(0.2, -0.1, 0.05)));
  const std::unique_ptr<ServoPlant> plant = MakeServoPlant(s);
  const Eigen::Isometry3d& world_T_target = plant->world_T_target();
  EXPECT_TRUE(world_T_target.isApprox(BodyToCvTarget(world_T_body), 1e-12));
  EXPECT_TRUE(DesiredCameraWorldPose(s).isApprox(world_T_target * DesiredTargetPose(s).inverse(),
                                                 1e-12));
  EXPECT_TRUE(InitialCameraWorldPose(s).isApprox(world_T_target * InitialTargetPose(s).inverse(),
                                                 1e-12));
  // And the target is in front of the desired camera, Z* away along its optical axis.
  const Eigen::Vector3d t = (DesiredCameraWorldPose(s).inverse() * world_T_target).translation();
  EXPECT_NEAR(t.z(), s.desired.depth_m, 1e-12);
}

// The paper's initial poses must keep the whole target in front of the camera. Whether it is in
// view at the scenario's fovy is printed, with the fovy that would show all of it, rather than
// asserted: the fix for a target out of view is the field of view or the target size, never the
// displacement (docs/domain.md, "Poses of a scenario"), and tuning those belongs to the servo
// loop's scenarios.
TEST(ScenarioPosesTest, PaperInitialPosesPutTheTargetInFront) {
  for (const char* file : {"scenarios/paper_sim_6dof.yaml", "scenarios/paper_b1_4dof.yaml",
                           "scenarios/paper_b2_6dof.yaml"}) {
    Scenario s = LoadScenario(test::SourcePath(file));
    const double aspect = static_cast<double>(s.camera.width) / s.camera.height;
    const Eigen::Isometry3d T = InitialTargetPose(s);
    const double h = s.target.size_m / 2;  // the shipped textures are square
    double need = 0;                       // largest tan(half vertical field of view) a point needs
    int inside = 0;
    for (double px : {-h, 0.0, h}) {
      for (double py : {-h, 0.0, h}) {
        Eigen::Vector3d p = T * Eigen::Vector3d(px, py, 0);
        ASSERT_GT(p.z(), 0.1) << file;
        double t = std::max(std::abs(p.y() / p.z()), std::abs(p.x() / p.z()) / aspect);
        need = std::max(need, t);
        inside += t <= std::tan(Rad(s.camera.fovy_deg) / 2);
      }
    }
    std::printf(
        "%s: %d of 9 target points (corners, edge midpoints, centre) in view at fovy %.0f deg;"
        " all in view needs fovy >= %.1f deg\n",
        file, inside, s.camera.fovy_deg, 2 * std::atan(need) * 180 / M_PI);
  }
}

}  // namespace
}  // namespace pmvs
