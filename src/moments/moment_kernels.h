// The inner loops of eq. (1)'s tiled evaluation (moments.cc has the algorithm), one set per
// instruction set: kernels_scalar.cc (any x86-64 or other CPU), kernels_avx2.cc (AVX2 + FMA),
// kernels_avx512.inc (AVX-512 F/BW, with or without VNNI). Each is compiled with its own flags and
// chosen at start-up (core/simd_dispatch.h, moments.cc); docs/benchmarks.md, "SIMD dispatch".
//
// Every set does the same floating-point operations in the same order, so all of them give
// bit-identical moments (tests/math/moments_simd_test.cc):
//  - vertical, 8-bit: exact int32 sums (the order does not matter);
//  - vertical, float: per column, a_l = fma(C(i, l), I_i, a_l) for rows i = 0.. with l <= i;
//  - horizontal: G_p = sum_u X(p, u) a(u) over 8 lanes (lane k takes u = 8 j + k, one fma per
//    term in increasing j), then ((l0 + l4) + (l2 + l6)) + ((l1 + l5) + (l3 + l7)), then the last
//    w mod 8 columns one fma each.
//
// This header is included by the files compiled with AVX flags: it holds declarations, data and
// static (internal-linkage) functions only, so no inline code compiled for AVX can be shared
// with, and picked by the linker for, code built for the baseline.
#pragma once
#include <cstddef>
#include <cstdint>

namespace pmvs::moment_kernels {

constexpr int kTile = 16;     // rows per integer tile; C(i, l) for i < 16 fits int16
constexpr int kMaxOrder = 12;
constexpr int kChunk = 32;    // columns per AVX-512 8-bit step (the slot order below)

// C(i, l) for i < kTile, l <= kMaxOrder (0 for l > i). Defined in kernels_scalar.cc.
extern const std::int32_t kTileBinom[kTile][kMaxOrder + 1];

// The column order of the tile buffers. The AVX-512 8-bit vertical pass pairs rows i and i+1
// column by column with an in-lane 16-bit unpack, so within every chunk of 32 columns it produces
// columns {0-3, 8-11, 16-19, 24-27} then {4-7, 12-15, 20-23, 28-31}. Every set stores its buffers
// (and moments.cc the x^p table) in that order, for both pixel types, so that the horizontal sums
// add the same terms in the same order everywhere. The last w mod 32 columns keep their place.
static inline int Slot(int u, int w) {
  const int full = w / kChunk * kChunk;
  if (u >= full) return u;
  const int c = u % kChunk, base = u - c;
  const int lane = c / 8, within = c % 8;
  return base + (within < 4 ? 0 : 16) + lane * 4 + within % 4;
}

// One tile of `rows` (<= kTile) rows starting at first_row (rows `stride` elements apart), w
// columns, order n: A (row-major (n + 1) x w, slot order) is overwritten with
// A_l(u) = sum_i C(i, l) I(u, i). scratch holds at least (n + 1) w elements.
using Vertical8Fn = void (*)(const std::uint8_t* first_row, std::ptrdiff_t stride, int rows,
                             int w, int n, std::int32_t* A, std::int32_t* scratch);
using VerticalFFn = void (*)(const float* first_row, std::ptrdiff_t stride, int rows, int w,
                             int n, double* A, double* scratch);
// G[p] = sum_u X[p w + u] a[u] for p < np, in the order above.
using Horizontal8Fn = void (*)(int np, const std::int32_t* a, const double* X, int w, double* G);
using HorizontalFFn = void (*)(int np, const double* a, const double* X, int w, double* G);

struct KernelSet {
  const char* name;  // "scalar", "avx2", "avx512-bw", "avx512-vnni"
  Vertical8Fn vertical8;
  VerticalFFn vertical_f;
  Horizontal8Fn horizontal8;
  HorizontalFFn horizontal_f;
};

extern const KernelSet kScalarKernels;
#if defined(PMVS_X86_KERNELS)
extern const KernelSet kAvx2Kernels;
extern const KernelSet kAvx512BwKernels;
extern const KernelSet kAvx512VnniKernels;
#endif

}  // namespace pmvs::moment_kernels
