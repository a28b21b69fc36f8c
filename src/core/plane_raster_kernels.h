// The inner loop of the plane raster (core/plane_raster.h has the algorithm and docs/robot_models.md,
// "The ray-cast renderer", the derivation), one version per instruction set:
// plane_raster_scalar.cc (any CPU), plane_raster_avx2.cc (AVX2), plane_raster_avx512.cc (AVX-512 F).
// Each is compiled with its own flags and -ffp-contract=off, and chosen at start-up
// (core/simd_dispatch.h).
//
// Every version does the same single-precision operations in the same order (no FMA, IEEE
// division, exact floor), so all give bit-identical images (tests/math/plane_raster_test.cc).
// Per sample at pixel column u of a sub-row, with the sub-sample offset o_j:
//   s = u + o_j;  w = cw + hw * s                  (the homography's denominator, eq. R1)
//   visible iff w > 0; inv = 1 / w
//   at level l: x = (cu_l + hu_l * s) * inv, y = (cv_l + hv_l * s) * inv  (the level's texels: eq.
//   R1 with the level's scale and offset folded in); bilinear in the level's pair grid
//   trilinear: value = v_l + f * (v_{l+1} - v_l) when the block's fraction f is not 0
// and a pixel's value is ((s_00 + s_01 + ...) + (s_10 + s_11 + ...) + ...) * (1 / (256 n^2)): the
// samples stay in the texels' 8.8 fixed-point scale (a power of two, so no rounding differs).
//
// This header is included by files compiled with AVX flags: it holds declarations and static
// (internal-linkage) functions only, so that no code compiled for AVX is shared with the baseline.
#pragma once
#include <cmath>
#include <cstdint>

namespace pmvs::raster_kernels {

constexpr int kBlock = 16;  // pixels per level-of-detail block (one AVX-512 vector)

// One mipmap level, stored as a grid of horizontal texel pairs: pair(gx, gy) holds, in its low
// and high 16 bits, the texels (gx - 1, gy - 1) and (gx, gy - 1) of the level in 8.8 fixed point,
// and the background outside the level. gx runs over 0..cols, gy over 0..rows + 1, so that the
// 2 x 2 texels of any bilinear footprint that touches the level are pair(gx, gy) (top) and
// pair(gx, gy + 1) (bottom, `stride` further on).
struct PairLevel {
  const std::uint32_t* pairs = nullptr;
  int cols = 0, rows = 0;
  int stride = 0;  // cols + 1
  // Level coordinates from level-0 texels: x_l = tu * scale_x + offset_x, y_l = tv * scale_y +
  // offset_y (scale = the level's size over level 0's, offset = scale / 2 - 1/2: texel centres).
  double scale_x = 1, offset_x = 0, scale_y = 1, offset_y = 0;
};

// One level's numerators along a sub-row: x_l w = cu + hu s, y_l w = cv + hv s.
struct LevelRow {
  float cu = 0, cv = 0, hu = 0, hv = 0;
};

// One sub-row of one image row: adds the sub-row's samples of every pixel into acc.
struct RasterRow {
  const PairLevel* levels = nullptr;
  int width = 0;     // pixels
  int n = 1;         // sub-samples per pixel side
  const float* offsets = nullptr;  // n sub-column offsets o_j, in pixels
  float cw = 0, hw = 0;            // the denominator along the sub-row: w = cw + hw s
  const LevelRow* level_rows = nullptr;  // per level, its numerators along the sub-row
  const std::int8_t* block_level = nullptr;  // per block of kBlock pixels: its level l
  const float* block_frac = nullptr;         // and its trilinear fraction f (0: level l alone)
  float background = 0;  // in the texels' 8.8 scale (256 x the gray level)
  float* acc = nullptr;  // width floats
  bool first = false;    // the first sub-row: acc is overwritten, else added to
  bool last = false;     // the last sub-row: acc is then multiplied by scale
  float scale = 1;
};
using RasterRowFn = void (*)(const RasterRow& row);

// A row of the depth image: Z = 1 / zi with zi = zi0 + dzi u, and 0 where zi <= 0 (eq. 11).
using DepthRowFn = void (*)(float zi0, float dzi, int width, float* depth);

// One set of row loops.
struct RasterKernels {
  RasterRowFn row;
  DepthRowFn depth_row;
};

extern const RasterKernels kScalarRaster;
#if defined(PMVS_X86_KERNELS)
extern const RasterKernels kAvx2Raster;
extern const RasterKernels kAvx512Raster;
#endif

// The 8.8 fixed-point texels of a pair, as floats in that scale.
static inline float PairLow(std::uint32_t p) { return static_cast<float>(p & 0xffffu); }
static inline float PairHigh(std::uint32_t p) { return static_cast<float>(p >> 16); }

// Bilinear value of level L at its texel coordinates (x, y); the background outside.
static inline float BilinearAt(const PairLevel& L, float x, float y, float background) {
  const float fx = std::floor(x), fy = std::floor(y);
  // Compared as floats first: a ray that grazes the plane has a huge or NaN coordinate.
  if (!(fx >= -1.0f && fx <= static_cast<float>(L.cols - 1) && fy >= -1.0f &&
        fy <= static_cast<float>(L.rows - 1))) {
    return background;
  }
  const float a = x - fx, b = y - fy;
  const int i = (static_cast<int>(fy) + 1) * L.stride + static_cast<int>(fx) + 1;
  const std::uint32_t top = L.pairs[i], bottom = L.pairs[i + L.stride];
  const float t0 = PairLow(top), t1 = PairHigh(top), b0 = PairLow(bottom), b1 = PairHigh(bottom);
  const float h0 = t0 + a * (t1 - t0), h1 = b0 + a * (b1 - b0);
  return h0 + b * (h1 - h0);
}

static inline float LevelAt(const RasterRow& r, int level, float s, float inv) {
  const LevelRow& lr = r.level_rows[level];
  const float x = (lr.cu + lr.hu * s) * inv, y = (lr.cv + lr.hv * s) * inv;
  return BilinearAt(r.levels[level], x, y, r.background);
}

// One sample: the homography at sub-sample column s, then the block's level(s).
static inline float SampleAt(const RasterRow& r, float s, int level, float frac) {
  const float w = r.cw + r.hw * s;
  if (!(w > 0.0f)) return r.background;  // the ray misses the plane (behind the camera)
  const float inv = 1.0f / w;
  const float v0 = LevelAt(r, level, s, inv);
  if (frac == 0.0f) return v0;
  const float v1 = LevelAt(r, level + 1, s, inv);
  return v0 + frac * (v1 - v0);
}

// Pixels [u0, u1) of a row, one sample at a time: the scalar version, and the other versions'
// tail (the last width mod their lane count pixels).
static inline void RowScalar(const RasterRow& r, int u0, int u1) {
  for (int u = u0; u < u1; ++u) {
    const int b = u / kBlock;
    const int level = r.block_level[b];
    const float frac = r.block_frac[b];
    float sum = 0;
    for (int j = 0; j < r.n; ++j) {
      const float x = SampleAt(r, static_cast<float>(u) + r.offsets[j], level, frac);
      sum = j == 0 ? x : sum + x;
    }
    const float total = r.first ? sum : r.acc[u] + sum;
    r.acc[u] = r.last ? total * r.scale : total;
  }
}

static inline void DepthScalar(float zi0, float dzi, int u0, int u1, float* depth) {
  for (int u = u0; u < u1; ++u) {
    const float zi = zi0 + dzi * static_cast<float>(u);
    depth[u] = zi > 0.0f ? 1.0f / zi : 0.0f;
  }
}

}  // namespace pmvs::raster_kernels
