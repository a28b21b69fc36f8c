// The fast renderer of a textured plane through a pinhole camera: the ray-cast plant's camera
// (plant/raycast_plant.h). It renders what core/plane_warp.h's WarpPlane renders (the same target
// frame, texel centres and background), in single precision, with SIMD row loops
// (core/plane_raster_kernels.h) and, where the plane is minified, mipmaps sampled trilinearly as
// MuJoCo's renderer samples its textures. docs/robot_models.md, "The ray-cast renderer", has the
// homography (eq. R1), the level of detail (eq. R2) and how it compares with MuJoCo's render.
//
// WarpPlane stays the double-precision reference that the math tests render with; this one is
// checked against it (tests/math/plane_raster_test.cc).
#pragma once
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "core/image.h"
#include "core/intrinsics.h"
#include "core/plane_raster_kernels.h"
#include "core/simd_dispatch.h"

namespace pmvs {

struct PlaneRasterOptions {
  int width = 320, height = 240;
  int supersample = 2;  // sub-samples per pixel side (box filter)
  bool mipmaps = true;  // false: level 0 only (bilinear), as WarpPlane
  int threads = 1;      // rows are split among this many threads
  std::optional<SimdPath> simd;  // empty: ActiveSimdPath(); every path gives the same image
};

class PlaneRaster {
 public:
  // texture: gray, 0..255 (kept in 8.8 fixed point, clamped into 0..255.996); texture_width_m:
  // its physical width, its height following the aspect ratio; background: the value around it.
  PlaneRaster(const GrayImage& texture, double texture_width_m, float background = 0);

  // The plane seen from c_T_o (target frame as in core/plane_warp.h) into *image (resized to
  // opt.height x opt.width; not rendered when null). depth, when not null: the depth Z (metres along the optical axis) of
  // the plane at each pixel centre, 0 where the ray misses it.
  void Render(const Eigen::Isometry3d& c_T_o, const Intrinsics& k, const PlaneRasterOptions& opt,
              GrayImage* image, DepthImage* depth = nullptr) const;
  GrayImage Render(const Eigen::Isometry3d& c_T_o, const Intrinsics& k,
                   const PlaneRasterOptions& opt) const;

  int levels() const { return static_cast<int>(levels_.size()); }

 private:
  void RenderRows(const Eigen::Isometry3d& c_T_o, const Intrinsics& k,
                  const PlaneRasterOptions& opt, raster_kernels::RasterRowFn row_fn, int v0,
                  int v1, GrayImage* image) const;

  std::vector<std::vector<std::uint32_t>> grids_;
  std::vector<raster_kernels::PairLevel> levels_;
  int cols_, rows_;
  double texel_;  // metres per level-0 texel
  float background_;
};

}  // namespace pmvs
