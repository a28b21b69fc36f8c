// Worlds: any MJCF file without pmvs's target (plant/world_resolve.h, docs/3d_scenes.md "Any MJCF
// world"). The shipped torus world's rendered depth puts every pixel on the analytic torus or on
// the floor; its desired pose is its desired_camera site's, with Z* measured along the optical
// axis; the stop rule reads the distance to the nearest geometry in view; and a world written in
// a folder of its own, which knows no robot, is servoed to its desired camera by the free camera.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "loop/servo_run.h"
#include "loop/servo_session.h"
#include "plant/servo_plant.h"
#include "plant/world_resolve.h"
#include "scenario/scenario.h"
#include "scenario/scenario_poses.h"
#include "test_support.h"

namespace pmvs {
namespace {

constexpr double kR = 0.15, kr = 0.06;  // scripts/make-mesh-world

// The signed distance of world point p from the torus lying on z = 0 (its axis the world z).
double TorusDistance(const Eigen::Vector3d& p) {
  const double q = std::hypot(p.x(), p.y()) - kR;
  return std::hypot(q, p.z() - kr) - kr;
}

// A world written to a scratch folder of its own, beside a copy of textures/natural.png named
// `texture`; returns the world file's path.
std::string ScratchWorld(const char* folder, const std::string& file, const std::string& texture,
                         const std::string& xml) {
  const std::string dir = test::ScratchDir(folder);
  std::filesystem::copy_file(test::SourcePath("textures/natural.png"), dir + "/" + texture,
                             std::filesystem::copy_options::overwrite_existing);
  std::ofstream(dir + "/" + file) << xml;
  return dir + "/" + file;
}

// world_T_camera (CV frame) with rotation R and position t.
Eigen::Isometry3d Pose(const Eigen::Matrix3d& R, const Eigen::Vector3d& t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R;
  T.translation() = t;
  return T;
}

// The largest entry of |A - B|.
double Apart(const Eigen::Isometry3d& A, const Eigen::Isometry3d& B) {
  return (A.matrix() - B.matrix()).cwiseAbs().maxCoeff();
}

Scenario Torus(std::vector<std::string> sets) {
  sets.insert(sets.begin(), {"scene=models/worlds/torus.xml", "robot.model=free_camera",
                             "camera.width=160", "camera.height=120"});
  return LoadDefaultScenario(sets);
}

TEST(WorldScene, TheDesiredPoseIsTheSitesAndZStarIsMeasuredOnTheAxis) {
  const Scenario sc = ResolveWorld(Torus({}));
  // The site: 0.8 m above the floor, looking down, image x along world +x (CV y = world -y).
  const Eigen::Isometry3d site =
      Pose(Eigen::Vector3d(1, -1, -1).asDiagonal().toDenseMatrix(), Eigen::Vector3d(0, 0, 0.8));
  EXPECT_NEAR(sc.desired.depth_m, 0.8, 1e-9);  // through the torus's hole, to the floor
  const Eigen::Isometry3d des = DesiredCameraWorldPose(sc);
  EXPECT_LT(Apart(des, site), 1e-12);
  // The pose convention's target frame is where the axis meets the floor.
  EXPECT_LT((BodyToCvTarget(TargetWorldPose(sc)).translation() - Eigen::Vector3d::Zero()).norm(),
            1e-9);
}

TEST(WorldScene, TheTorusWorldsDepthLiesOnTheTorusOrTheFloor) {
  for (const char* rotation : {"[0,0,0]", "[12,-8,15]"}) {
    const Scenario sc = ResolveWorld(Torus({"initial.translation_m=[0.02,-0.03,0.05]",
                                            std::string("initial.rotation_deg=") + rotation}));
    std::unique_ptr<ServoPlant> p = MakeServoPlant(sc);
    const Eigen::Isometry3d w_T_c = InitialCameraWorldPose(sc);
    p->PlaceCamera(w_T_c);
    EXPECT_LT((p->CameraPose().matrix() - w_T_c.matrix()).cwiseAbs().maxCoeff(), 1e-9);
    GrayImage gray;
    DepthImage depth;
    p->RenderGrayDepth(&gray, &depth);
    const Intrinsics& k = p->intrinsics();
    int torus = 0, floor = 0, lit = 0;
    double worst = 0;
    for (int v = 0; v < depth.rows(); ++v) {
      for (int u = 0; u < depth.cols(); ++u) {
        const double Z = depth(v, u);
        ASSERT_GT(Z, 0) << "every pixel sees the floor or the torus";
        const Eigen::Vector3d w = w_T_c * Eigen::Vector3d(k.x(u) * Z, k.y(v) * Z, Z);
        if (std::abs(w.z()) < 5e-4) {
          ++floor;
          continue;
        }
        ++torus;
        lit += gray(v, u) > 0;
        worst = std::max(worst, std::abs(TorusDistance(w)));
      }
    }
    std::printf("[world] torus at rotation %s: %d torus pixels (%d lit), %d floor, worst offset "
                "%.3f mm\n", rotation, torus, lit, floor, 1e3 * worst);
    EXPECT_GT(torus, 1500);
    EXPECT_GT(lit, torus * 9 / 10);
    EXPECT_GT(floor, 1000);
    // The mesh's facets lie inside the torus: by r (1 - cos(pi / 24)) = 0.51 mm across the 24
    // around the minor circle, and by up to (R + r)(1 - cos(pi / 72)) = 0.20 mm across the 72
    // around the major one; the depth buffer's rounding adds micrometres.
    EXPECT_LT(worst, 8e-4);
  }
}

// plane_crossed in a world: the nearest geometry along the rays of the view. Above the torus's
// crest, looking down, it is the height above the crest (2 r = 0.12 m).
TEST(WorldScene, TheStopRuleReadsTheNearestGeometryInView) {
  const Scenario sc = ResolveWorld(Torus({}));
  std::unique_ptr<ServoPlant> p = MakeServoPlant(sc);
  for (const double h : {0.5, 0.2, 0.13}) {
    Eigen::Isometry3d w_T_c = DesiredCameraWorldPose(sc);
    w_T_c.translation() = Eigen::Vector3d(kR, 0, h);
    p->PlaceCamera(w_T_c);
    EXPECT_NEAR(p->SurfaceDistance(p->TargetInCamera()), h - 2 * kr, 1e-4) << "at height " << h;
  }
}

// A world in a folder of its own (not the share folder), knowing no robot: a textured poster and
// a box on a black floor, the desired camera 0.7 m away and tilted 20 degrees. The free camera
// starts 3 cm and 4 degrees off and the luminance law brings it to the site's pose.
TEST(WorldScene, AUsersOwnWorldIsServoedToItsDesiredCamera) {
  const std::string world = ScratchWorld("user_world", "my world.xml", "poster.png",
                                         R"(<mujoco model="my_world">
  <asset>
    <texture name="poster" type="2d" file="poster.png"/>
    <material name="poster" texture="poster" specular="0" shininess="0"/>
    <material name="black" rgba="0 0 0 1" specular="0"/>
  </asset>
  <worldbody>
    <light directional="true" castshadow="false" dir="-0.3 -0.2 -1" diffuse="0.7 0.7 0.7"/>
    <geom name="floor" type="plane" size="4 4 0.1" material="black"/>
    <geom name="poster" type="box" size="0.25 0.25 0.004" pos="1 0.5 0.004" material="poster"/>
    <geom name="box" type="box" size="0.04 0.06 0.03" pos="1.05 0.45 0.038" material="poster"/>
    <site name="desired_camera" pos="1 0.26 0.66" euler="20 0 0"/>
  </worldbody>
</mujoco>
)");
  const Scenario sc = LoadDefaultScenario(
      {"scene=" + world, "robot.model=free_camera", "camera.width=160",
       "camera.height=120", "servo.law=luminance", "initial.translation_m=[0.02,-0.01,0.02]",
       "initial.rotation_deg=[2,-3,2]"});
  RunOptions o;
  o.out_dir = std::filesystem::path(world).parent_path().string() + "/run";
  o.progress = false;
  o.force = true;
  const RunResult r = RunServo(sc, o);
  const double mm = r.summary["final_pose_error"]["translation_norm_mm"];
  std::printf("[world] user's world, luminance: %s after %d iterations, %.3f mm\n",
              r.summary["status"].get<std::string>().c_str(), r.iterations, mm);
  EXPECT_TRUE(r.success);
  EXPECT_LT(mm, 1.0);
  // The pose it arrived at is the site's (euler 20 0 0: the camera tilted about world x).
  const Scenario resolved = ResolveWorld(sc);
  const Eigen::Isometry3d site = Pose(
      Eigen::AngleAxisd(20 * M_PI / 180, Eigen::Vector3d::UnitX()).toRotationMatrix() *
          Eigen::Vector3d(1, -1, -1).asDiagonal(),
      Eigen::Vector3d(1, 0.26, 0.66));
  EXPECT_LT(Apart(DesiredCameraWorldPose(resolved), site), 1e-9);
}

// A session in a world resets to another initial pose in the same world (the reset compares the
// scenarios as given, not as resolved).
TEST(WorldScene, ASessionInAWorldResets) {
  RunOptions o;
  o.write_files = false;
  o.progress = false;
  ServoSession session(Torus({"servo.law=pgm", "initial.translation_m=[0.01,0,0.02]"}), o);
  for (int i = 0; i < 3 && !session.done(); ++i) session.Step(Vector6d::Zero());
  EXPECT_NO_THROW(session.Reset(Torus({"servo.law=pgm", "initial.translation_m=[-0.02,0.01,0]"}), o));
  EXPECT_FALSE(session.done());
}

// A desired camera looking horizontally along world +x at a wall: the target frame's normal is
// the world's x, where R = Rx Ry Rz has its gimbal lock; the desired pose is still the site's. A
// collision box in geom group 3 (not rendered) stands in front of the wall, and Z* is measured to
// the wall, as the camera sees it.
TEST(WorldScene, AHorizontalDesiredCameraAndAnUnrenderedGeom) {
  const std::string world = ScratchWorld("wall_world", "wall.xml", "wall.png",
                                         R"(<mujoco model="wall">
  <asset>
    <texture name="wall" type="2d" file="wall.png"/>
    <material name="wall" texture="wall"/>
  </asset>
  <worldbody>
    <light directional="true" dir="1 0 0"/>
    <geom name="wall" type="box" size="0.01 0.5 0.5" pos="1.5 0 1" material="wall"/>
    <geom name="collider" type="box" size="0.05 0.05 0.05" pos="1 0 1" group="3"/>
    <site name="desired_camera" pos="0.7 0 1" xyaxes="0 -1 0 0 0 1"/>
  </worldbody>
</mujoco>
)");
  const Scenario sc = ResolveWorld(LoadDefaultScenario(
      {"scene=" + world, "robot.model=free_camera", "camera.width=160",
       "camera.height=120", "initial.translation_m=[0,0,0]", "initial.rotation_deg=[0,0,0]"}));
  EXPECT_NEAR(sc.desired.depth_m, 0.79, 1e-9);  // to the wall's face at x = 1.49
  Eigen::Matrix3d R;
  R.col(0) = Eigen::Vector3d(0, -1, 0);  // CV x: the MuJoCo camera's x
  R.col(1) = Eigen::Vector3d(0, 0, -1);  // CV y: minus its y
  R.col(2) = Eigen::Vector3d(1, 0, 0);   // CV z: minus its z, looking along +x
  EXPECT_LT(Apart(DesiredCameraWorldPose(sc), Pose(R, Eigen::Vector3d(0.7, 0, 1))), 1e-9);
}

}  // namespace
}  // namespace pmvs
