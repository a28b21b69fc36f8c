// The plane raster's row loop with AVX2, 8 pixels a step (core/plane_raster_kernels.h): the scalar
// version's operations, lane by lane, with masked gathers of the level's texel pairs.
#include <immintrin.h>

#include "core/plane_raster_kernels.h"

namespace pmvs::raster_kernels {
namespace {

// a <= b as unsigned 32-bit integers, lane by lane (all ones where true).
__m256i LessEqualUnsigned(__m256i a, __m256i b) {
  return _mm256_cmpeq_epi32(_mm256_min_epu32(a, b), a);
}

// Bilinear values of one level at 8 sub-sample columns s (the level's numerators times inv); the
// background where `live` is clear or the footprint misses the level.
__m256 Level8(const RasterRow& r, int level, __m256 s, __m256 inv, __m256 live, __m256 background) {
  const PairLevel& L = r.levels[level];
  const LevelRow& lr = r.level_rows[level];
  const __m256 x = _mm256_mul_ps(_mm256_add_ps(_mm256_set1_ps(lr.cu), _mm256_mul_ps(_mm256_set1_ps(lr.hu), s)), inv);
  const __m256 y = _mm256_mul_ps(_mm256_add_ps(_mm256_set1_ps(lr.cv), _mm256_mul_ps(_mm256_set1_ps(lr.hv), s)), inv);
  const __m256 fx = _mm256_floor_ps(x), fy = _mm256_floor_ps(y);
  // floor in [-1, cols - 1] exactly where cvtt(floor) + 1 lies in [0, cols] as an unsigned (an
  // out-of-range or NaN float converts to 0x80000000): the scalar version's float test.
  const __m256i one = _mm256_set1_epi32(1);
  const __m256i ix = _mm256_add_epi32(_mm256_cvttps_epi32(fx), one);
  const __m256i iy = _mm256_add_epi32(_mm256_cvttps_epi32(fy), one);
  const __m256i inm = _mm256_and_si256(
      _mm256_castps_si256(live),
      _mm256_and_si256(LessEqualUnsigned(ix, _mm256_set1_epi32(L.cols)),
                       LessEqualUnsigned(iy, _mm256_set1_epi32(L.rows))));
  if (_mm256_movemask_ps(_mm256_castsi256_ps(inm)) == 0) return background;
  const __m256 a = _mm256_sub_ps(x, fx), b = _mm256_sub_ps(y, fy);
  const __m256i idx = _mm256_add_epi32(_mm256_mullo_epi32(iy, _mm256_set1_epi32(L.stride)), ix);
  const __m256i zero = _mm256_setzero_si256();
  const int* base = reinterpret_cast<const int*>(L.pairs);
  const __m256i top = _mm256_mask_i32gather_epi32(zero, base, idx, inm, 4);
  const __m256i bottom = _mm256_mask_i32gather_epi32(
      zero, base, _mm256_add_epi32(idx, _mm256_set1_epi32(L.stride)), inm, 4);
  const __m256i mask16 = _mm256_set1_epi32(0xffff);
  const __m256 t0 = _mm256_cvtepi32_ps(_mm256_and_si256(top, mask16));
  const __m256 t1 = _mm256_cvtepi32_ps(_mm256_srli_epi32(top, 16));
  const __m256 b0 = _mm256_cvtepi32_ps(_mm256_and_si256(bottom, mask16));
  const __m256 b1 = _mm256_cvtepi32_ps(_mm256_srli_epi32(bottom, 16));
  const __m256 h0 = _mm256_add_ps(t0, _mm256_mul_ps(a, _mm256_sub_ps(t1, t0)));
  const __m256 h1 = _mm256_add_ps(b0, _mm256_mul_ps(a, _mm256_sub_ps(b1, b0)));
  const __m256 v = _mm256_add_ps(h0, _mm256_mul_ps(b, _mm256_sub_ps(h1, h0)));
  return _mm256_blendv_ps(background, v, _mm256_castsi256_ps(inm));
}

void Avx2Row(const RasterRow& r) {
  const __m256 lane = _mm256_setr_ps(0, 1, 2, 3, 4, 5, 6, 7);
  const __m256 background = _mm256_set1_ps(r.background);
  const __m256 cw = _mm256_set1_ps(r.cw), hw = _mm256_set1_ps(r.hw);
  const int full = r.width / 8 * 8;
  for (int u = 0; u < full; u += 8) {
    const int level = r.block_level[u / kBlock];
    const float frac = r.block_frac[u / kBlock];
    const __m256 base = _mm256_add_ps(_mm256_set1_ps(static_cast<float>(u)), lane);
    __m256 sum = _mm256_setzero_ps();
    for (int j = 0; j < r.n; ++j) {
      const __m256 s = _mm256_add_ps(base, _mm256_set1_ps(r.offsets[j]));
      const __m256 w = _mm256_add_ps(cw, _mm256_mul_ps(hw, s));
      const __m256 live = _mm256_cmp_ps(w, _mm256_setzero_ps(), _CMP_GT_OQ);
      __m256 x = background;
      if (_mm256_movemask_ps(live) != 0) {
        const __m256 inv = _mm256_div_ps(_mm256_set1_ps(1.0f), w);
        x = Level8(r, level, s, inv, live, background);
        if (frac != 0.0f) {
          const __m256 x1 = Level8(r, level + 1, s, inv, live, background);
          x = _mm256_add_ps(x, _mm256_mul_ps(_mm256_set1_ps(frac), _mm256_sub_ps(x1, x)));
        }
      }
      sum = j == 0 ? x : _mm256_add_ps(sum, x);
    }
    float* out = r.acc + u;
    const __m256 total = r.first ? sum : _mm256_add_ps(_mm256_loadu_ps(out), sum);
    _mm256_storeu_ps(out, r.last ? _mm256_mul_ps(total, _mm256_set1_ps(r.scale)) : total);
  }
  RowScalar(r, full, r.width);
}

void Avx2DepthRow(float zi0, float dzi, int width, float* depth) {
  const __m256 lane = _mm256_setr_ps(0, 1, 2, 3, 4, 5, 6, 7);
  const int full = width / 8 * 8;
  for (int u = 0; u < full; u += 8) {
    const __m256 x = _mm256_add_ps(_mm256_set1_ps(static_cast<float>(u)), lane);
    const __m256 zi = _mm256_add_ps(_mm256_set1_ps(zi0), _mm256_mul_ps(_mm256_set1_ps(dzi), x));
    const __m256 ahead = _mm256_cmp_ps(zi, _mm256_setzero_ps(), _CMP_GT_OQ);
    _mm256_storeu_ps(depth + u, _mm256_and_ps(ahead, _mm256_div_ps(_mm256_set1_ps(1.0f), zi)));
  }
  DepthScalar(zi0, dzi, full, width, depth);
}

}  // namespace

const RasterKernels kAvx2Raster = {Avx2Row, Avx2DepthRow};

}  // namespace pmvs::raster_kernels
