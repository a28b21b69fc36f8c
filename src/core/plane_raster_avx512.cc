// The plane raster's row loop with AVX-512 F, 16 pixels a step (core/plane_raster_kernels.h): the
// scalar version's operations, lane by lane, with masked gathers of the level's texel pairs.
#include <immintrin.h>

#include "core/plane_raster_kernels.h"

namespace pmvs::raster_kernels {
namespace {

// Bilinear values of one level at 16 sub-sample columns s (the level's numerators times inv);
// the background where `live` is clear or the footprint misses the level.
__m512 Level16(const RasterRow& r, int level, __m512 s, __m512 inv, __mmask16 live,
               __m512 background) {
  const PairLevel& L = r.levels[level];
  const LevelRow& lr = r.level_rows[level];
  const __m512 x = _mm512_mul_ps(_mm512_add_ps(_mm512_set1_ps(lr.cu), _mm512_mul_ps(_mm512_set1_ps(lr.hu), s)), inv);
  const __m512 y = _mm512_mul_ps(_mm512_add_ps(_mm512_set1_ps(lr.cv), _mm512_mul_ps(_mm512_set1_ps(lr.hv), s)), inv);
  const __m512 fx = _mm512_floor_ps(x), fy = _mm512_floor_ps(y);
  // floor in [-1, cols - 1] exactly where cvtt(floor) + 1 lies in [0, cols] as an unsigned
  // (an out-of-range or NaN float converts to 0x80000000): the scalar version's float test.
  const __m512i one = _mm512_set1_epi32(1);
  const __m512i ix = _mm512_add_epi32(_mm512_cvttps_epi32(fx), one);
  const __m512i iy = _mm512_add_epi32(_mm512_cvttps_epi32(fy), one);
  __mmask16 in = _mm512_mask_cmple_epu32_mask(live, ix, _mm512_set1_epi32(L.cols));
  in = _mm512_mask_cmple_epu32_mask(in, iy, _mm512_set1_epi32(L.rows));
  if (in == 0) return background;
  const __m512 a = _mm512_sub_ps(x, fx), b = _mm512_sub_ps(y, fy);
  const __m512i idx = _mm512_add_epi32(_mm512_mullo_epi32(iy, _mm512_set1_epi32(L.stride)), ix);
  const __m512i zero = _mm512_setzero_si512();
  const __m512i top = _mm512_mask_i32gather_epi32(zero, in, idx, L.pairs, 4);
  const __m512i bottom =
      _mm512_mask_i32gather_epi32(zero, in, _mm512_add_epi32(idx, _mm512_set1_epi32(L.stride)), L.pairs, 4);
  const __m512i mask16 = _mm512_set1_epi32(0xffff);
  const __m512 t0 = _mm512_cvtepi32_ps(_mm512_and_si512(top, mask16));
  const __m512 t1 = _mm512_cvtepi32_ps(_mm512_srli_epi32(top, 16));
  const __m512 b0 = _mm512_cvtepi32_ps(_mm512_and_si512(bottom, mask16));
  const __m512 b1 = _mm512_cvtepi32_ps(_mm512_srli_epi32(bottom, 16));
  const __m512 h0 = _mm512_add_ps(t0, _mm512_mul_ps(a, _mm512_sub_ps(t1, t0)));
  const __m512 h1 = _mm512_add_ps(b0, _mm512_mul_ps(a, _mm512_sub_ps(b1, b0)));
  const __m512 v = _mm512_add_ps(h0, _mm512_mul_ps(b, _mm512_sub_ps(h1, h0)));
  return _mm512_mask_blend_ps(in, background, v);
}

void Avx512Row(const RasterRow& r) {
  const __m512 lane = _mm512_setr_ps(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
  const __m512 background = _mm512_set1_ps(r.background);
  const __m512 cw = _mm512_set1_ps(r.cw), hw = _mm512_set1_ps(r.hw);
  const int full = r.width / kBlock * kBlock;
  for (int u = 0; u < full; u += kBlock) {
    const int level = r.block_level[u / kBlock];
    const float frac = r.block_frac[u / kBlock];
    const __m512 base = _mm512_add_ps(_mm512_set1_ps(static_cast<float>(u)), lane);
    __m512 sum = _mm512_setzero_ps();
    for (int j = 0; j < r.n; ++j) {
      const __m512 s = _mm512_add_ps(base, _mm512_set1_ps(r.offsets[j]));
      const __m512 w = _mm512_add_ps(cw, _mm512_mul_ps(hw, s));
      const __mmask16 live = _mm512_cmp_ps_mask(w, _mm512_setzero_ps(), _CMP_GT_OQ);
      __m512 x = background;
      if (live != 0) {
        const __m512 inv = _mm512_div_ps(_mm512_set1_ps(1.0f), w);
        x = Level16(r, level, s, inv, live, background);
        if (frac != 0.0f) {
          const __m512 x1 = Level16(r, level + 1, s, inv, live, background);
          x = _mm512_add_ps(x, _mm512_mul_ps(_mm512_set1_ps(frac), _mm512_sub_ps(x1, x)));
        }
      }
      sum = j == 0 ? x : _mm512_add_ps(sum, x);
    }
    float* out = r.acc + u;
    const __m512 total = r.first ? sum : _mm512_add_ps(_mm512_loadu_ps(out), sum);
    _mm512_storeu_ps(out, r.last ? _mm512_mul_ps(total, _mm512_set1_ps(r.scale)) : total);
  }
  RowScalar(r, full, r.width);
}

void Avx512DepthRow(float zi0, float dzi, int width, float* depth) {
  const __m512 lane = _mm512_setr_ps(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
  const int full = width / 16 * 16;
  for (int u = 0; u < full; u += 16) {
    const __m512 x = _mm512_add_ps(_mm512_set1_ps(static_cast<float>(u)), lane);
    const __m512 zi = _mm512_add_ps(_mm512_set1_ps(zi0), _mm512_mul_ps(_mm512_set1_ps(dzi), x));
    const __mmask16 ahead = _mm512_cmp_ps_mask(zi, _mm512_setzero_ps(), _CMP_GT_OQ);
    _mm512_storeu_ps(depth + u, _mm512_maskz_div_ps(ahead, _mm512_set1_ps(1.0f), zi));
  }
  DepthScalar(zi0, dzi, full, width, depth);
}

}  // namespace

const RasterKernels kAvx512Raster = {Avx512Row, Avx512DepthRow};

}  // namespace pmvs::raster_kernels
