// The AVX-512 moment kernels (moment_kernels.h), included by kernels_avx512_bw.cc (F/BW:
// madd + add) and kernels_avx512_vnni.cc (F/BW/VNNI: one dpwssd), each compiled with its own
// -m flags (CMakeLists.txt) and used only when the CPU has them (core/simd_dispatch.h). The includer
// defines PMVS_KERNEL_SET (the table's name) and PMVS_KERNEL_NAME. Everything but the table has
// internal linkage, and no library header with inline code is included.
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

// 8-bit: two rows x 32 columns per step, int16 x int16 -> int32 multiply-add pairs. N is the
// order as a compile-time constant, so that the 2 (N + 1) accumulators live in registers.
template <int N>
void Vertical8N(const std::uint8_t* first_row, std::ptrdiff_t stride, int rows, int w,
                std::int32_t* A) {
  const int full = w / kChunk * kChunk;
  const int pairs = (rows + 1) / 2;
  // coef[j][l] = C(2j, l) in the low and C(2j+1, l) in the high 16 bits (0 past the last row).
  std::int32_t coef[kTile / 2][N + 1];
  for (int j = 0; j < pairs; ++j) {
    for (int l = 0; l <= N; ++l) {
      const std::uint32_t c0 = static_cast<std::uint32_t>(kTileBinom[2 * j][l]);
      const std::uint32_t c1 =
          2 * j + 1 < rows ? static_cast<std::uint32_t>(kTileBinom[2 * j + 1][l]) : 0u;
      coef[j][l] = static_cast<std::int32_t>((c1 << 16) | c0);
    }
  }
  for (int u0 = 0; u0 < full; u0 += kChunk) {
    __m512i lo[N + 1], hi[N + 1];
#pragma GCC unroll 16
    for (int l = 0; l <= N; ++l) lo[l] = hi[l] = _mm512_setzero_si512();
    for (int j = 0; j < pairs; ++j) {
      const std::uint8_t* r0 = first_row + (2 * j) * stride + u0;
      const std::uint8_t* r1 = 2 * j + 1 < rows ? r0 + stride : r0;  // coefficient 0 then
      const __m512i a =
          _mm512_cvtepu8_epi16(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(r0)));
      const __m512i b =
          _mm512_cvtepu8_epi16(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(r1)));
      const __m512i plo = _mm512_unpacklo_epi16(a, b), phi = _mm512_unpackhi_epi16(a, b);
      // C(i, l) = 0 for l > i: the coefficient is 0 there, the multiply-add harmless.
#pragma GCC unroll 16
      for (int l = 0; l <= N; ++l) {
        const __m512i c = _mm512_set1_epi32(coef[j][l]);
#if defined(__AVX512VNNI__)
        lo[l] = _mm512_dpwssd_epi32(lo[l], plo, c);
        hi[l] = _mm512_dpwssd_epi32(hi[l], phi, c);
#else
        lo[l] = _mm512_add_epi32(lo[l], _mm512_madd_epi16(plo, c));
        hi[l] = _mm512_add_epi32(hi[l], _mm512_madd_epi16(phi, c));
#endif
      }
    }
#pragma GCC unroll 16
    for (int l = 0; l <= N; ++l) {
      std::int32_t* dst = A + static_cast<std::size_t>(l) * w + u0;
      _mm512_storeu_si512(dst, lo[l]);
      _mm512_storeu_si512(dst + 16, hi[l]);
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

// Float: eight columns per step in double, one accumulator per l. Columns u..u+3 and u+4..u+7
// are consecutive in slot order, each half stored where Slot puts its first column.
template <int N>
void VerticalFN(const float* first_row, std::ptrdiff_t stride, int rows, int w, double* A) {
  const int w8 = w / 8 * 8;
  double cf[kTile][N + 1];  // C(i, l), loaded once per tile
  for (int i = 0; i < kTile; ++i)
    for (int l = 0; l <= N; ++l) cf[i][l] = kTileBinom[i][l];
  for (int u = 0; u < w8; u += 8) {
    __m512d acc[N + 1];
#pragma GCC unroll 16
    for (int l = 0; l <= N; ++l) acc[l] = _mm512_setzero_pd();
    for (int i = 0; i < rows; ++i) {
      const __m512d v = _mm512_cvtps_pd(_mm256_loadu_ps(first_row + i * stride + u));
#pragma GCC unroll 16
      for (int l = 0; l <= N; ++l) {
        if (l <= i) acc[l] = _mm512_fmadd_pd(_mm512_set1_pd(cf[i][l]), v, acc[l]);
      }
    }
    const int s0 = Slot(u, w), s1 = Slot(u + 4, w);
#pragma GCC unroll 16
    for (int l = 0; l <= N; ++l) {
      double* dst = A + static_cast<std::size_t>(l) * w;
      _mm256_storeu_pd(dst + s0, _mm512_castpd512_pd256(acc[l]));
      _mm256_storeu_pd(dst + s1, _mm512_extractf64x4_pd(acc[l], 1));
    }
  }
  for (int u = w8; u < w; ++u) {  // beyond the last chunk: natural order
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

__m512d Load8(const std::int32_t* a) {
  return _mm512_cvtepi32_pd(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(a)));
}
__m512d Load8(const double* a) { return _mm512_loadu_pd(a); }

// G[p] = sum_u X[p * w + u] a[u] for p < NP (compile-time, accumulators in registers).
template <int NP, typename Acc>
void HorizontalN(const Acc* a, const double* X, int w, double* G) {
  const int w8 = w / 8 * 8;
  __m512d acc[NP];
#pragma GCC unroll 16
  for (int p = 0; p < NP; ++p) acc[p] = _mm512_setzero_pd();
  for (int u = 0; u < w8; u += 8) {
    const __m512d av = Load8(a + u);
#pragma GCC unroll 16
    for (int p = 0; p < NP; ++p) acc[p] = _mm512_fmadd_pd(_mm512_loadu_pd(X + p * w + u), av, acc[p]);
  }
  for (int p = 0; p < NP; ++p) {
    // ((l0 + l4) + (l2 + l6)) + ((l1 + l5) + (l3 + l7)), spelled out (moment_kernels.h).
    const __m256d t = _mm256_add_pd(_mm512_castpd512_pd256(acc[p]), _mm512_extractf64x4_pd(acc[p], 1));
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

const KernelSet PMVS_KERNEL_SET = {PMVS_KERNEL_NAME, &Vertical8, &VerticalF,
                                   &Horizontal<std::int32_t>, &Horizontal<double>};

}  // namespace pmvs::moment_kernels
