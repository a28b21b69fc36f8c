// Measures where MuJoCo's camera puts known 3D points: white emissive spheres on a black target
// are projected through CameraPoseFromSite and CameraIntrinsics, then found in the rendered image
// (intensity centroid). This fixes the principal point ((W-1)/2 vs W/2) by measurement, at a
// straight-down and at a tilted pose.
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "core/pose.h"
#include "render/renderer.h"
#include "robot/camera_pose.h"
#include "robot/inverse_kinematics.h"
#include "robot/scene_loader.h"
#include "test_support.h"

namespace pmvs {
namespace {

constexpr double kRadius = 0.006;  // m

std::vector<Eigen::Vector3d> Markers() {
  std::vector<Eigen::Vector3d> p;
  for (int i = -2; i <= 2; ++i) {
    for (int j = -2; j <= 2; ++j) p.emplace_back(0.06 * i + 0.01 * j, 0.06 * j, kRadius);
  }
  return p;
}

struct Measured {
  double max_error = 0;
  Eigen::Vector2d mean_offset = Eigen::Vector2d::Zero();  // measured - predicted, px
};

Measured Measure(double rx, double ry, double rz, const char* label) {
  const std::string dir = test::ScratchDir("projection");
  cv::imwrite(dir + "/black.png", cv::Mat(64, 64, CV_8UC3, cv::Scalar(0, 0, 0)));
  SceneOptions so;
  so.scene_path = test::SourcePath("models/scene_plane.xml");
  so.texture_path = dir + "/black.png";
  Scene scene = LoadScene(so);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = MujocoToCvRotation() * RotationXYZ(rx, ry, rz);
  pose.translation() = Eigen::Vector3d(0.01, -0.02, 0) - pose.linear() * Eigen::Vector3d(0, 0, 0.8);
  PlaceCamera(scene.model.get(), scene.data.get(), scene.site_id, pose);

  RenderOptions ro;
  ro.width = 320;
  ro.height = 240;
  ro.msaa = 4;  // smooth sphere edges: the centroid then has no rasterisation jitter
  Renderer renderer(scene.model.get(), ro);
  const auto markers = Markers();
  renderer.set_scene_hook([&](mjvScene* scn) {
    for (const auto& p : markers) {
      if (scn->ngeom >= scn->maxgeom) return;
      mjvGeom* g = scn->geoms + scn->ngeom++;
      const mjtNum size[3] = {kRadius, kRadius, kRadius};
      const mjtNum pos[3] = {p.x(), p.y(), p.z()};
      const mjtNum mat[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
      const float rgba[4] = {1, 1, 1, 1};
      mjv_initGeom(g, mjGEOM_SPHERE, size, pos, mat, rgba);
      g->emission = 1;  // saturates to 255: a uniform disc, no shading bias in the centroid
      g->specular = 0;
      g->category = mjCAT_DECOR;
    }
  });
  const GrayImage gray = renderer.RenderGray(scene.data.get(), scene.camera_id);
  const Intrinsics k = renderer.intrinsics(scene.camera_id);
  const Eigen::Isometry3d c_T_w = CameraPoseFromSite(scene.data.get(), scene.site_id).inverse();

  Measured out;
  for (const auto& p : markers) {
    const Eigen::Vector3d pc = c_T_w * p;
    const double u = k.u(pc.x() / pc.z()), v = k.v(pc.y() / pc.z());
    double sw = 0, su = 0, sv = 0;
    const int r = 9;
    for (int y = static_cast<int>(std::round(v)) - r; y <= static_cast<int>(std::round(v)) + r; ++y) {
      for (int x = static_cast<int>(std::round(u)) - r; x <= static_cast<int>(std::round(u)) + r; ++x) {
        if (x < 0 || y < 0 || x >= gray.cols() || y >= gray.rows()) continue;
        sw += gray(y, x);
        su += gray(y, x) * x;
        sv += gray(y, x) * y;
      }
    }
    EXPECT_GT(sw, 255.0 * 10) << "marker not found near (" << u << ", " << v << ")";
    const Eigen::Vector2d e(su / sw - u, sv / sw - v);
    out.max_error = std::max(out.max_error, e.norm());
    out.mean_offset += e / markers.size();
  }
  std::printf("%s: %zu markers at 320x240, cx = (W-1)/2: max error %.3f px, mean offset (%.3f, %.3f) "
              "px; with cx = W/2 the mean offset would be (%.3f, %.3f) px\n",
              label, markers.size(), out.max_error, out.mean_offset.x(), out.mean_offset.y(),
              out.mean_offset.x() - 0.5, out.mean_offset.y() - 0.5);
  return out;
}

TEST(Projection, StraightDownPoseWithinHalfAPixel) {
  const Measured m = Measure(0, 0, 0.17, "straight down");
  EXPECT_LT(m.max_error, 0.5);
  // The principal point: a W/2 convention would show up as a 0.5 px mean offset.
  EXPECT_LT(m.mean_offset.norm(), 0.1);
}

TEST(Projection, TiltedPoseWithinHalfAPixel) {
  const Measured m = Measure(0.35, -0.3, 0.4, "tilted");
  EXPECT_LT(m.max_error, 0.5);
  EXPECT_LT(m.mean_offset.norm(), 0.1);
}

}  // namespace
}  // namespace pmvs
