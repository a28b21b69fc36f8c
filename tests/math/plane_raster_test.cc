// The fast plane renderer (core/plane_raster.h) against its independent truths: the
// double-precision reference warp (core/plane_warp.h) without mipmaps, a 16 x 16 box-filtered
// reference where the plane is minified (what mipmaps approximate), the plane's own geometry for
// the depth image, and itself across instruction sets and thread counts (bit for bit).
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "core/plane_raster.h"
#include "core/plane_warp.h"
#include "core/simd_dispatch.h"
#include "test_support.h"

namespace pmvs {
namespace {

Intrinsics Camera(int w, int h) {
  Intrinsics k;
  k.fy = 0.5 * h / std::tan(22.5 * M_PI / 180);  // fovy 45 deg, as MuJoCo's camera
  k.fx = k.fy;
  k.cx = 0.5 * (w - 1);
  k.cy = 0.5 * (h - 1);
  return k;
}

Eigen::Isometry3d Pose(double z, double rx_deg, double ry_deg, double rz_deg,
                       Eigen::Vector3d offset = Eigen::Vector3d::Zero()) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(rx_deg * M_PI / 180, Eigen::Vector3d::UnitX()) *
                Eigen::AngleAxisd(ry_deg * M_PI / 180, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(rz_deg * M_PI / 180, Eigen::Vector3d::UnitZ()))
                   .toRotationMatrix();
  T.translation() = Eigen::Vector3d(0, 0, z) + offset;
  return T;
}

// A sharp texture: independent uniform gray levels, texel by texel.
GrayImage RandomTexture(int cols, int rows, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0, 255);
  GrayImage t(rows, cols);
  for (int i = 0; i < t.size(); ++i) t.data()[i] = u(rng);
  return t;
}

GrayImage Checker(int size) {
  GrayImage t(size, size);
  for (int v = 0; v < size; ++v)
    for (int u = 0; u < size; ++u) t(v, u) = (u + v) % 2 ? 255.0f : 0.0f;
  return t;
}

// Poses from close (the plane magnified) to far and grazing, and one whose horizon crosses the
// image (rays above it never meet the plane).
std::vector<Eigen::Isometry3d> Poses() {
  return {Pose(0.5, 0, 0, 0), Pose(0.8, 8, -12, 25, {0.03, -0.02, 0}),
          Pose(2.5, -20, 15, -40), Pose(0.9, 65, 0, 10), Pose(0.6, -80, 0, 0, {0, 0.1, 0})};
}

bool SameBits(const GrayImage& a, const GrayImage& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::memcmp(a.data(), b.data(), sizeof(float) * a.size()) == 0;
}

TEST(PlaneRaster, EveryInstructionSetGivesTheSameImagesBitForBit) {
  const PlaneRaster raster(RandomTexture(300, 200, 1), 0.4);
  for (int n : {2, 3}) {
    for (const Eigen::Isometry3d& T : Poses()) {
      PlaneRasterOptions o;
      o.width = 333;  // not a multiple of 8 or 16: the tails too
      o.height = 177;
      o.supersample = n;
      o.simd = SimdPath::kScalar;
      GrayImage scalar, image;
      DepthImage scalar_depth, depth;
      raster.Render(T, Camera(o.width, o.height), o, &scalar, &scalar_depth);
      for (SimdPath p : SupportedSimdPaths()) {
        o.simd = p;
        raster.Render(T, Camera(o.width, o.height), o, &image, &depth);
        EXPECT_TRUE(SameBits(image, scalar))
            << SimdPathName(p) << ", " << n << " x " << n << " at z " << T.translation().z();
        EXPECT_TRUE(SameBits(depth, scalar_depth)) << SimdPathName(p);
      }
    }
  }
}

TEST(PlaneRaster, ThreadsGiveTheSameImageBitForBit) {
  const PlaneRaster raster(RandomTexture(256, 256, 2), 0.4);
  PlaneRasterOptions o;
  o.width = 320;
  o.height = 240;
  for (const Eigen::Isometry3d& T : Poses()) {
    o.threads = 1;
    const GrayImage one = raster.Render(T, Camera(320, 240), o);
    o.threads = 3;
    EXPECT_TRUE(SameBits(raster.Render(T, Camera(320, 240), o), one));
  }
}

// Without mipmaps the raster is the reference warp in single precision, with its texels in 8.8
// fixed point: at most a few hundredths of a gray level apart, on smooth and on sharp textures,
// square and not, at every pose.
TEST(PlaneRaster, WithoutMipmapsItIsTheReferenceWarp) {
  const std::vector<GrayImage> textures = {test::SmoothTexture(256), RandomTexture(300, 200, 3)};
  for (const GrayImage& tex : textures) {
    const PlaneRaster raster(tex, 0.4);
    for (const Eigen::Isometry3d& T : Poses()) {
      const Intrinsics k = Camera(160, 120);
      PlaneRasterOptions o;
      o.width = 160;
      o.height = 120;
      o.mipmaps = false;
      PlaneWarpOptions w;
      w.width = 160;
      w.height = 120;
      w.supersample = 2;
      const GrayImage ref = WarpPlane(tex, 0.4, T, k, w);
      const GrayImage fast = raster.Render(T, k, o);
      const double max_diff = (fast - ref).abs().maxCoeff();
      const double mean_diff = (fast - ref).abs().mean();
      EXPECT_LT(max_diff, 0.05) << "texture " << tex.cols() << " at z " << T.translation().z();
      EXPECT_LT(mean_diff, 0.005);
    }
  }
}

// Where every sub-sample covers less than a texel, the level of detail is level 0 alone.
TEST(PlaneRaster, AMagnifiedPlaneIsSampledFromLevelZeroAlone) {
  const PlaneRaster raster(RandomTexture(256, 256, 4), 0.4);
  PlaneRasterOptions o;
  o.width = 640;
  o.height = 480;
  const Intrinsics k = Camera(640, 480);
  const Eigen::Isometry3d T = Pose(0.4, 5, -5, 30);  // about 0.5 texel per sub-sample
  const GrayImage mip = raster.Render(T, k, o);
  o.mipmaps = false;
  EXPECT_TRUE(SameBits(mip, raster.Render(T, k, o)));
  EXPECT_EQ(raster.levels(), 9);  // 256 x 256 down to 1 x 1
}

// A texel-sized checker board far away: its true image is its area average over each pixel
// (here the reference warp box-filtered 16 x 16 per pixel). Bilinear sub-samples of level 0
// alias; the mipmapped raster is close to the truth.
TEST(PlaneRaster, MipmapsKeepAFarOrGrazingPlaneFromAliasing) {
  const GrayImage tex = Checker(256);
  const PlaneRaster raster(tex, 0.4);
  const Intrinsics k = Camera(160, 120);
  for (const Eigen::Isometry3d& T : {Pose(2.0, 0, 0, 20), Pose(1.0, 60, 0, 5)}) {
    PlaneWarpOptions w;
    w.width = 160;
    w.height = 120;
    w.supersample = 16;
    const GrayImage truth = WarpPlane(tex, 0.4, T, k, w);
    PlaneRasterOptions o;
    o.width = 160;
    o.height = 120;
    const double mip_error = (raster.Render(T, k, o) - truth).abs().mean();
    o.mipmaps = false;
    const double level0_error = (raster.Render(T, k, o) - truth).abs().mean();
    std::printf("[raster] checker at z %.1f: mean |error| %.2f with mipmaps, %.2f without\n",
                T.translation().z(), mip_error, level0_error);
    EXPECT_LT(mip_error, 0.25 * level0_error);
    EXPECT_LT(mip_error, 6.0);
  }
}

// Each pixel centre back-projected at its depth lies on the target plane (its z = 0); a pixel
// whose ray misses the plane has depth 0.
TEST(PlaneRaster, DepthIsThePlanesDepthAtEachPixelCentre) {
  const PlaneRaster raster(test::SmoothTexture(128), 0.4);
  const Intrinsics k = Camera(160, 120);
  PlaneRasterOptions o;
  o.width = 160;
  o.height = 120;
  for (const Eigen::Isometry3d& T : Poses()) {
    GrayImage image;
    DepthImage depth;
    raster.Render(T, k, o, &image, &depth);
    const Eigen::Isometry3d o_T_c = T.inverse();
    int misses = 0;
    for (int v = 0; v < 120; ++v) {
      for (int u = 0; u < 160; ++u) {
        const Eigen::Vector3d ray(k.x(u), k.y(v), 1);
        const double Z = depth(v, u);
        if (Z == 0) {
          // The ray is parallel to the plane or meets it behind the camera.
          const Eigen::Vector3d n = T.linear().col(2);
          EXPECT_LE(n.dot(ray) * n.dot(T.translation()), 1e-12);
          ++misses;
          continue;
        }
        EXPECT_GT(Z, 0);
        EXPECT_NEAR((o_T_c * (Z * ray)).z(), 0, 1e-6 * Z) << u << ", " << v;
      }
    }
    if (std::abs(T.linear()(1, 2)) > 0.98) {
      EXPECT_GT(misses, 0);  // the horizon is in view
    }
  }
}

}  // namespace
}  // namespace pmvs
