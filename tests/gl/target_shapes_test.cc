// The target's shapes (target.shape, robot/target_surface.h; docs/3d_scenes.md): each loads,
// renders through the MuJoCo plant, and its rendered depth puts every pixel that sees the target
// on the analytic surface. Each pixel's depth Z is back-projected to the target body's frame
// (x right, y up, z out of the face) and its offset from the surface measured
// (SurfaceOffset): within 0.3 mm at every target pixel (the mesh's chords on a 64 x 64 grid
// are 0.05 mm from the curved surfaces), at the desired view and a tilted one. Pixels on the
// floor (3 mm below the lowest point) are set apart, and so are the blocks' pixels within 2 mm
// of a cell's edge, where the walls are. The ray-cast plant refuses a shape other than the plane.
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "core/error.h"
#include "plant/servo_plant.h"
#include "robot/target_surface.h"
#include "scenario/scenario.h"
#include "scenario/scenario_poses.h"

namespace pmvs {
namespace {

constexpr double kHalf = 0.2;  // textures/natural.png at target.size_m 0.4: 0.4 x 0.4 m

TEST(TargetShapes, EveryShapesDepthLiesOnItsSurface) {
  const char* shapes[] = {"relief", "fold", "cylinder", "blocks"};
  const char* views[][2] = {{"[0,0,0]", "[0,0,0]"}, {"[0.03,-0.02,0.1]", "[8,-6,20]"}};
  for (const char* shape : shapes) {
    for (const auto& view : views) {
      const Scenario sc = LoadDefaultScenario(
          {"camera.width=160", "camera.height=120", "texture=textures/natural.png",
           "robot.model=free_camera", std::string("target.shape.kind=") + shape,
           std::string("initial.translation_m=") + view[0],
           std::string("initial.rotation_deg=") + view[1]});
      std::unique_ptr<ServoPlant> p = MakeServoPlant(sc);
      p->PlaceCamera(p->world_T_target() * InitialTargetPose(sc).inverse());
      GrayImage gray;
      DepthImage depth;
      p->RenderGrayDepth(&gray, &depth);
      const TargetShape& s = sc.target.shape;
      const double floor_z = TargetMesh(s, 2 * kHalf, 2 * kHalf).min_z - 0.003;
      const Eigen::Isometry3d o_T_c = p->TargetInCamera().inverse();
      const Intrinsics& k = p->intrinsics();
      double worst = 0;
      int on_target = 0, floor = 0, textured = 0;
      for (int v = 0; v < depth.rows(); ++v) {
        for (int u = 0; u < depth.cols(); ++u) {
          const double Z = depth(v, u);
          if (!(Z > 0)) continue;
          const Eigen::Vector3d o = o_T_c * Eigen::Vector3d(k.x(u) * Z, k.y(v) * Z, Z);
          const Eigen::Vector3d b(o.x(), -o.y(), -o.z());  // CV target frame -> body frame
          if (std::abs(b.z() - floor_z) < 1e-3) {
            ++floor;
            continue;
          }
          if (s.kind == TargetShapeKind::kBlocks) {
            const double cell = 2 * kHalf / 4;
            const double ex = std::remainder(b.x() + kHalf, cell), ey = std::remainder(b.y() + kHalf, cell);
            if (std::abs(ex) < 0.002 || std::abs(ey) < 0.002) continue;
          }
          ++on_target;
          textured += gray(v, u) > 0;
          worst = std::max(worst, std::abs(SurfaceOffset(s, 2 * kHalf, 2 * kHalf, b)));
        }
      }
      std::printf("[shape] %-8s at %-18s: %5d target pixels (%d lit), %5d floor, worst offset "
                  "%.3f mm\n",
                  shape, view[0], on_target, textured, floor, 1e3 * worst);
      EXPECT_GT(on_target, 2000) << shape;
      EXPECT_GT(textured, on_target / 2) << shape;
      EXPECT_LT(worst, 3e-4) << shape << " at " << view[0];
    }
  }
}

// plane_crossed reads the optical centre's distance from the surface (PlantWorld::SurfaceDistance):
// above the relief's bump at (w/4, h/4), 0.8 m from the base plane, it is 0.8 m - A; the plane's
// is the base plane's.
TEST(TargetShapes, TheStopRuleMeasuresTheDistanceFromTheSurface) {
  for (const char* kind : {"plane", "relief"}) {
    const Scenario sc = LoadDefaultScenario({"camera.width=160", "camera.height=120",
                                             "texture=textures/natural.png", "robot.model=free_camera",
                                             std::string("target.shape.kind=") + kind,
                                             "target.shape.amplitude_m=0.04"});
    std::unique_ptr<ServoPlant> p = MakeServoPlant(sc);
    // Camera frame = CV target frame moved back along -z (towards the camera side) and over the
    // bump: body (0.1, 0.1) is CV (0.1, -0.1).
    Eigen::Isometry3d c_T_o = Eigen::Isometry3d::Identity();
    c_T_o.translation() = Eigen::Vector3d(-0.1, 0.1, 0.8);
    const double d = p->SurfaceDistance(c_T_o);
    std::printf("[shape] %s: distance %.6f m\n", kind, d);
    EXPECT_NEAR(d, std::string(kind) == "plane" ? 0.8 : 0.76, 1e-9) << kind;
  }
}

TEST(TargetShapes, TheRaycastPlantRefusesAShapeOtherThanThePlane) {
  const Scenario sc =
      LoadDefaultScenario({"robot.model=raycast", "target.shape.kind=relief"});
  try {
    MakeServoPlant(sc);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("target.shape.kind"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pmvs
