// Depth from every plant (plant/servo_plant.h, RenderGrayDepth; docs/architecture.md, "Depth"):
// at three poses, the depth that the MuJoCo plants read from the depth buffer and the one the
// ray-cast plant computes equal the analytic depth of the target plane, Z = 1 / (A x + B y + C)
// (eq. 11 with the plane of the true pose), at every pixel whose centre sees the target; and the
// gray image that comes with it is the plant's RenderGray.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/plane_warp.h"
#include "io/png_codec.h"
#include "loop/servo_run.h"
#include "plant/servo_plant.h"
#include "run_support.h"
#include "scenario/scenario.h"
#include "scenario/scenario_poses.h"

namespace pmvs {
namespace {

struct View {
  const char* name;
  const char* translation;  // initial.translation_m
  const char* rotation;     // initial.rotation_deg
};

// The target's half extents in its own frame (scenarios/README.md: the texture's width is
// target.size_m, its height follows the aspect ratio: textures/natural.png is square).
constexpr double kHalfWidth = 0.2, kHalfHeight = 0.2;

TEST(PlantDepth, EveryPlantsDepthIsThePlanesAnalyticDepthWhereTheTargetIsSeen) {
  const View views[] = {
      {"desired", "[0,0,0]", "[0,0,0]"},
      {"tilted", "[0.03,-0.02,0.1]", "[8,-6,20]"},
      {"near", "[0.01,-0.02,-0.3]", "[12,-10,-40]"},
  };
  for (const char* model : {"free_camera", "gantry", "raycast"}) {
    for (const View& view : views) {
      const Scenario sc = LoadDefaultScenario(
          {"camera.width=160", "camera.height=120", "texture=textures/natural.png",
           std::string("robot.model=") + model,
           std::string("initial.translation_m=") + view.translation,
           std::string("initial.rotation_deg=") + view.rotation});
      std::unique_ptr<ServoPlant> p = MakeServoPlant(sc);
      p->PlaceCamera(p->world_T_target() * InitialTargetPose(sc).inverse());
      GrayImage gray;
      DepthImage depth;
      p->RenderGrayDepth(&gray, &depth);
      ASSERT_EQ(depth.rows(), 120);
      ASSERT_EQ(depth.cols(), 160);
      const GrayImage alone = p->RenderGray();
      EXPECT_EQ((gray - alone).abs().maxCoeff(), 0.0f) << model << " " << view.name;

      const Eigen::Isometry3d c_T_o = p->TargetInCamera(), o_T_c = c_T_o.inverse();
      const Plane plane = PlaneFromPose(c_T_o);
      const Intrinsics& k = p->intrinsics();
      // A pixel counts when its centre's ray meets the target at least 2 pixel footprints inside
      // its edge: the depth buffer is sampled at pixel centres, but the edge pixels' rasterised
      // coverage differs with the GL's rounding.
      double worst = 0, worst_all = 0;
      int seen = 0;
      for (int v = 0; v < depth.rows(); ++v) {
        for (int u = 0; u < depth.cols(); ++u) {
          const double x = k.x(u), y = k.y(v), zi = plane.InverseDepth(x, y);
          if (!(zi > 0)) continue;
          const double Z = 1 / zi;
          if (depth(v, u) > 0) worst_all = std::max(worst_all, std::abs(depth(v, u) - Z) / Z);
          const Eigen::Vector3d o = o_T_c * Eigen::Vector3d(x * Z, y * Z, Z);
          const double margin = 2 * Z / k.fx;
          if (std::abs(o.x()) > kHalfWidth - margin || std::abs(o.y()) > kHalfHeight - margin)
            continue;
          ++seen;
          worst = std::max(worst, std::abs(depth(v, u) - Z) / Z);
        }
      }
      std::printf("[depth] %-11s %-7s: %d target pixels, max |Z - Z_plane| / Z = %.2e (%.2e "
                  "over every pixel)\n", model, view.name, seen, worst, worst_all);
      EXPECT_GT(seen, 2000) << model << " " << view.name;
      EXPECT_LT(worst, 1e-4) << model << " " << view.name;
    }
  }
}

TEST(PlantDepth, TheMujocoPlantsReadNothingSeenAsZero) {
  // Looking up from below the floor at a grazing angle leaves sky in the view: the far plane.
  const Scenario sc = LoadDefaultScenario({"camera.width=160", "camera.height=120",
                                           "robot.model=free_camera",
                                           "initial.rotation_deg=[-80,0,0]"});
  std::unique_ptr<ServoPlant> p = MakeServoPlant(sc);
  p->PlaceCamera(p->world_T_target() * InitialTargetPose(sc).inverse());
  GrayImage gray;
  DepthImage depth;
  p->RenderGrayDepth(&gray, &depth);
  const int none = (depth.array() == 0.0f).count();
  std::printf("[depth] grazing free camera: %d of %ld pixels without a return\n", none,
              static_cast<long>(depth.size()));
  EXPECT_GT(none, 0);
  EXPECT_TRUE(((depth.array() == 0.0f) || (depth.array() > 0.0f)).all());
  EXPECT_TRUE(depth.allFinite());
}

DecodedImage ReadPng(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  return DecodePng(path, bytes.str(), PngRead::kUnchanged);
}

// perturbations.depth_sensor reaches the desired view's depth at teach too (servo.depth: desired),
// without its latency: desired_depth.png, the map the law was taught with, is the render
// quantised to the sensor's 50 mm steps; and a sensor that returns nothing beyond 0.5 m leaves
// the law no depth to teach with, so the run stops at its first frame, singular.
TEST(PlantDepth, TheDepthSensorTakesTheDesiredViewsDepthToo) {
  const std::vector<std::string> base = {"robot.model=raycast", "camera.width=160",
                                         "camera.height=120", "servo.law=luminance",
                                         "servo.depth=desired", "output.depth_frames=true",
                                         "output.frame_every=0", "servo.max_iterations=3"};
  std::vector<std::string> sets = base;
  sets.push_back("perturbations.depth_sensor={quantize_mm: 50, latency_frames: 2}");
  const Scenario sc = LoadDefaultScenario(sets);
  RunOptions o;
  o.out_dir = test::ScratchDir("taught_depth");
  o.progress = false;
  RunServo(sc, o);
  std::unique_ptr<ServoPlant> p = MakeServoPlant(sc);
  p->PlaceCamera(p->world_T_target() * DesiredTargetPose(sc).inverse());
  GrayImage gray;
  DepthImage depth;
  p->RenderGrayDepth(&gray, &depth);
  const DecodedImage png = ReadPng(o.out_dir + "/desired_depth.png");
  int off = 0;
  for (int v = 0; v < 120; ++v)
    for (int u = 0; u < 160; ++u)
      off += static_cast<long>(png.Sample(u, v, 0)) != 50 * std::lround(depth(v, u) / 0.05);
  EXPECT_EQ(off, 0);
  EXPECT_EQ(png.Sample(80, 60, 0) % 50, 0u);

  sets = base;
  sets.push_back("perturbations.depth_sensor={max_range_m: 0.5}");
  RunOptions none = o;
  none.out_dir = test::ScratchDir("taught_depth_none");
  const RunResult r = RunServo(LoadDefaultScenario(sets), none);
  EXPECT_EQ(r.summary["status"], "singular") << r.summary["message"];
  EXPECT_LE(r.iterations, 1);
}

// output.depth_frames: desired_depth.png and frames/depth_NNNNN.png, 16-bit millimetres, equal to
// the plant's depth of the same pose rounded to the nearest millimetre.
TEST(PlantDepth, DepthFramesAreTheDepthInMillimetres) {
  const Scenario sc = LoadDefaultScenario(
      {"robot.model=raycast", "camera.width=160", "camera.height=120",
       "output.depth_frames=true", "output.frame_every=3", "servo.max_iterations=4"});
  RunOptions o;
  o.out_dir = test::ScratchDir("depth_frames");
  o.progress = false;
  RunServo(sc, o);
  std::unique_ptr<ServoPlant> p = MakeServoPlant(sc);
  for (const char* which : {"desired", "initial"}) {
    p->PlaceCamera(p->world_T_target() * (std::string(which) == "desired"
                                              ? DesiredTargetPose(sc)
                                              : InitialTargetPose(sc))
                                             .inverse());
    GrayImage gray;
    DepthImage depth;
    p->RenderGrayDepth(&gray, &depth);
    const DecodedImage png = ReadPng(o.out_dir + (std::string(which) == "desired"
                                                      ? "/desired_depth.png"
                                                      : "/frames/depth_00000.png"));
    ASSERT_EQ(png.depth, 16);
    ASSERT_EQ(png.channels, 1);
    ASSERT_EQ(png.width, 160);
    ASSERT_EQ(png.height, 120);
    int off = 0;
    for (int v = 0; v < 120; ++v)
      for (int u = 0; u < 160; ++u)
        off += static_cast<long>(png.Sample(u, v, 0)) != std::lround(1000.0 * depth(v, u));
    std::printf("[depth] %s depth PNG: centre %u mm, %d pixels off the rounded depth\n", which,
                png.Sample(80, 60, 0), off);
    EXPECT_EQ(off, 0) << which;
  }
  std::ifstream third(o.out_dir + "/frames/depth_00003.png");
  EXPECT_TRUE(third.good());
}

}  // namespace
}  // namespace pmvs
