// The AVX2 + FMA moment kernels (moment_kernels.h), compiled with -mavx2 -mfma (CMakeLists.txt)
// and used only when the CPU has both (core/simd_dispatch.h). Nothing here is shared with other
// files: everything but the kernel table has internal linkage, and no library header with inline
// code is included.
#include <immintrin.h>

#include "moments/moment_kernels.h"

namespace pmvs::moment_kernels {
namespace {

int Min(int a, int b) { return a < b ? a : b; }

// The columns at and after `from`, natural order (Slot is the identity there), exact integers.
void Vertical8Tail(const std::uint8_t* first_row, std::ptrdiff_t stride, int rows, int w, int n,
                   int from, std::int32_t* A) {
  for (int l = 0; l <= n; ++l) {
    for (int u = from; u < w; ++u) A[static_cast<std::size_t>(l) * w + u] = 0;
  }
  for (int i = 0; i < rows; ++i) {
    const std::uint8_t* r = first_row + i * stride;
    for (int l = 0; l <= Min(n, i); ++l) {
      std::int32_t* a = A + static_cast<std::size_t>(l) * w;
      for (int u = from; u < w; ++u) a[u] += kTileBinom[i][l] * r[u];
    }
  }
}

// Two rows x 16 columns per step: the rows' 16-bit pixels interleaved pairwise, times
// (C(2j, l), C(2j+1, l)) with one madd. Within a chunk of 32 columns, half h (16 columns) gives
// columns 16h + {0-3, 8-11} (the low unpack, slots 8h..8h+7) and 16h + {4-7, 12-15} (the high
// one, slots 16 + 8h..).
template <int N>
void Vertical8N(const std::uint8_t* first_row, std::ptrdiff_t stride, int rows, int w,
                std::int32_t* A) {
  const int full = w / kChunk * kChunk;
  const int pairs = (rows + 1) / 2;
  std::int32_t coef[kTile / 2][N + 1];
  for (int j = 0; j < pairs; ++j) {
    for (int l = 0; l <= N; ++l) {
      const std::uint32_t c0 = static_cast<std::uint32_t>(kTileBinom[2 * j][l]);
      const std::uint32_t c1 =
          2 * j + 1 < rows ? static_cast<std::uint32_t>(kTileBinom[2 * j + 1][l]) : 0u;
      coef[j][l] = static_cast<std::int32_t>((c1 << 16) | c0);
    }
  }
  for (int u0 = 0; u0 < full; u0 += 16) {
    __m256i lo[N + 1], hi[N + 1];
#pragma GCC unroll 16
    for (int l = 0; l <= N; ++l) lo[l] = hi[l] = _mm256_setzero_si256();
    for (int j = 0; j < pairs; ++j) {
      const std::uint8_t* r0 = first_row + (2 * j) * stride + u0;
      const std::uint8_t* r1 = 2 * j + 1 < rows ? r0 + stride : r0;  // coefficient 0 then
      const __m256i a = _mm256_cvtepu8_epi16(_mm_loadu_si128(reinterpret_cast<const __m128i*>(r0)));
      const __m256i b = _mm256_cvtepu8_epi16(_mm_loadu_si128(reinterpret_cast<const __m128i*>(r1)));
      const __m256i plo = _mm256_unpacklo_epi16(a, b), phi = _mm256_unpackhi_epi16(a, b);
#pragma GCC unroll 16
      for (int l = 0; l <= N; ++l) {
        const __m256i c = _mm256_set1_epi32(coef[j][l]);
        lo[l] = _mm256_add_epi32(lo[l], _mm256_madd_epi16(plo, c));
        hi[l] = _mm256_add_epi32(hi[l], _mm256_madd_epi16(phi, c));
      }
    }
    const int base = u0 / kChunk * kChunk, h = (u0 - base) / 16;
#pragma GCC unroll 16
    for (int l = 0; l <= N; ++l) {
      std::int32_t* dst = A + static_cast<std::size_t>(l) * w + base + 8 * h;
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(dst), lo[l]);
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(dst + 16), hi[l]);
    }
  }
  if (full < w) Vertical8Tail(first_row, stride, rows, w, N, full, A);
}

template <int... Ns>
struct Vertical8Table {
  static constexpr void (*kFns[])(const std::uint8_t*, std::ptrdiff_t, int, int,
                                  std::int32_t*) = {&Vertical8N<Ns>...};
};

void Vertical8(const std::uint8_t* first_row, std::ptrdiff_t stride, int rows, int w, int n,
               std::int32_t* A, std::int32_t*) {
  Vertical8Table<0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12>::kFns[n](first_row, stride, rows, w, A);
}

// Four columns per step in double, one accumulator per l; 4 consecutive columns stay
// consecutive in slot order.
template <int N>
void VerticalFN(const float* first_row, std::ptrdiff_t stride, int rows, int w, double* A) {
  const int w4 = w / 4 * 4;
  double cf[kTile][N + 1];  // C(i, l), loaded once per tile
  for (int i = 0; i < kTile; ++i)
    for (int l = 0; l <= N; ++l) cf[i][l] = kTileBinom[i][l];
  for (int u = 0; u < w4; u += 4) {
    __m256d acc[N + 1];
#pragma GCC unroll 16
    for (int l = 0; l <= N; ++l) acc[l] = _mm256_setzero_pd();
    for (int i = 0; i < rows; ++i) {
      const __m256d v = _mm256_cvtps_pd(_mm_loadu_ps(first_row + i * stride + u));
#pragma GCC unroll 16
      for (int l = 0; l <= N; ++l) {
        if (l <= i) acc[l] = _mm256_fmadd_pd(_mm256_set1_pd(cf[i][l]), v, acc[l]);
      }
    }
    const int s = Slot(u, w);
#pragma GCC unroll 16
    for (int l = 0; l <= N; ++l) _mm256_storeu_pd(A + static_cast<std::size_t>(l) * w + s, acc[l]);
  }
  for (int u = w4; u < w; ++u) {  // beyond the last chunk: natural order
    double acc[N + 1] = {};
    for (int i = 0; i < rows; ++i) {
      const double v = first_row[i * stride + u];
      for (int l = 0; l <= Min(N, i); ++l) acc[l] = __builtin_fma(cf[i][l], v, acc[l]);
    }
    for (int l = 0; l <= N; ++l) A[static_cast<std::size_t>(l) * w + u] = acc[l];
  }
}

template <int... Ns>
struct VerticalFTable {
  static constexpr void (*kFns[])(const float*, std::ptrdiff_t, int, int, double*) = {
      &VerticalFN<Ns>...};
};

void VerticalF(const float* first_row, std::ptrdiff_t stride, int rows, int w, int n, double* A,
               double*) {
  VerticalFTable<0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12>::kFns[n](first_row, stride, rows, w, A);
}

__m256d Load4(const std::int32_t* a) {
  return _mm256_cvtepi32_pd(_mm_loadu_si128(reinterpret_cast<const __m128i*>(a)));
}
__m256d Load4(const double* a) { return _mm256_loadu_pd(a); }

// Lanes 0-3 in lo, 4-7 in hi: the 8-lane order of moment_kernels.h.
template <int NP, typename Acc>
void HorizontalN(const Acc* a, const double* X, int w, double* G) {
  const int w8 = w / 8 * 8;
  __m256d lo[NP], hi[NP];
#pragma GCC unroll 16
  for (int p = 0; p < NP; ++p) lo[p] = hi[p] = _mm256_setzero_pd();
  for (int u = 0; u < w8; u += 8) {
    const __m256d a0 = Load4(a + u), a1 = Load4(a + u + 4);
#pragma GCC unroll 16
    for (int p = 0; p < NP; ++p) {
      lo[p] = _mm256_fmadd_pd(_mm256_loadu_pd(X + p * w + u), a0, lo[p]);
      hi[p] = _mm256_fmadd_pd(_mm256_loadu_pd(X + p * w + u + 4), a1, hi[p]);
    }
  }
  for (int p = 0; p < NP; ++p) {
    const __m256d t = _mm256_add_pd(lo[p], hi[p]);  // l0 + l4, l1 + l5, l2 + l6, l3 + l7
    const __m128d s = _mm_add_pd(_mm256_castpd256_pd128(t), _mm256_extractf128_pd(t, 1));
    double g = _mm_cvtsd_f64(s) + _mm_cvtsd_f64(_mm_unpackhi_pd(s, s));
    for (int u = w8; u < w; ++u) g = __builtin_fma(X[p * w + u], static_cast<double>(a[u]), g);
    G[p] = g;
  }
}

template <typename Acc, int... Ns>
struct HorizontalTable {
  static constexpr void (*kFns[])(const Acc*, const double*, int, double*) = {
      &HorizontalN<Ns, Acc>...};
};

template <typename Acc>
void Horizontal(int np, const Acc* a, const double* X, int w, double* G) {
  HorizontalTable<Acc, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13>::kFns[np - 1](a, X, w, G);
}

}  // namespace

const KernelSet kAvx2Kernels = {"avx2", &Vertical8, &VerticalF, &Horizontal<std::int32_t>,
                                &Horizontal<double>};

}  // namespace pmvs::moment_kernels
