// Evaluation of eq. (1), m_pq = sum over pixels of x^p y^q I dA.
//
// Both pixel types take the same tiled path (8-bit is the hot one, see docs/benchmarks.md): exact
// integer arithmetic inside tiles of kTile rows (double for float images), double across them.
//  1. Vertical, integer: for the tile starting at row t, A_l(u) = sum_{i < kTile} C(i, l) I(u, t+i)
//     for l = 0..n, with the binomial basis C(i, l) (<= C(15, 7) = 6435, so the products fit int16
//     x int16 -> int32 multiply-adds, and A_l <= 255 C(16, l+1) < 2^22: exact, no overflow).
//  2. Horizontal, double: G_pl = sum_u x_u^p A_l(u) for p + l <= n.
//  3. Back to powers of y: y_{t+i} = Y + h i with h = 1/fy, so y^q = sum_r C(q,r) Y^(q-r) h^r i^r,
//     and i^r = sum_l S2(r,l) l! C(i,l) (Stirling numbers of the second kind). Hence
//     y^q = sum_l U_ql C(i, l) with U_ql = sum_{r=l..q} C(q,r) Y^(q-r) h^r S2(r,l) l!, a sum of
//     terms that shrink like (kTile / fy)^r (no cancellation), and m_pq += sum_{l<=q} U_ql G_pl.
// Per pixel that is about (n + 1) integer multiply-adds and (n+1)(n+2)/(2 kTile) double FMAs.
#include "moments/moments.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/error.h"

#if defined(__AVX512F__)
#include <immintrin.h>
#endif

namespace pmvs {
namespace {

constexpr int kTile = 16;  // rows per integer tile; C(i, l) for i < 16 fits int16

template <typename Image>
Roi CheckedRoi(const Image& image, const Intrinsics& k, const MomentOptions& opt) {
  if (image.rows() == 0 || image.cols() == 0) {
    throw InputError("moments: the image is empty (0 pixels)");
  }
  if (opt.order < 0 || opt.order > 12) {
    throw InputError("moments: order " + std::to_string(opt.order) + " is out of range 0..12");
  }
  ValidateIntrinsics(k);
  Roi roi = opt.roi;
  if (roi.empty()) roi = {0, 0, static_cast<int>(image.cols()), static_cast<int>(image.rows())};
  if (roi.u0 < 0 || roi.v0 < 0 || roi.u1 > image.cols() || roi.v1 > image.rows()) {
    throw InputError("moments: the region of interest lies outside the " +
                     std::to_string(image.cols()) + "x" + std::to_string(image.rows()) +
                     " image");
  }
  return roi;
}

// M(q, p) = sum_v y^q S_p(v) -> Moments, with the intensity and pixel-area scale.
Moments Finish(const Eigen::MatrixXd& M, const Intrinsics& k, const MomentOptions& opt) {
  const int n = opt.order;
  const double scale = opt.intensity_scale * (opt.pixel_area ? k.pixel_area() : 1.0);
  Moments m(n);
  for (int p = 0; p <= n; ++p) {
    for (int q = 0; p + q <= n; ++q) m(p, q) = scale * M(q, p);
  }
  return m;
}

// Binomial coefficients C(a, b) for a, b <= 16 (exact in double and in int).
struct Binomials {
  double c[17][17] = {};
  Binomials() {
    for (int a = 0; a <= 16; ++a) {
      c[a][0] = 1;
      for (int b = 1; b <= a; ++b) c[a][b] = c[a - 1][b - 1] + c[a - 1][b];
    }
  }
};
const Binomials kBinom;

// S2(r, l) l!: the number of surjections of r onto l, so that i^r = sum_l S2(r,l) l! C(i,l).
struct Surjections {
  double s[13][13] = {};
  Surjections() {
    // S2(r, l) l! = l (S2(r-1, l-1) (l-1)! + S2(r-1, l) l!)
    s[0][0] = 1;
    for (int r = 1; r <= 12; ++r) {
      for (int l = 1; l <= r; ++l) s[r][l] = l * (s[r - 1][l - 1] + s[r - 1][l]);
    }
  }
};
const Surjections kSurj;

// Column layout of the tile buffers. The AVX-512 vertical pass pairs rows i and i+1 column by
// column with an in-lane 16-bit unpack, so within every chunk of 32 columns it produces columns
// {0-3, 8-11, 16-19, 24-27} then {4-7, 12-15, 20-23, 28-31}. The buffers (and the x^p table)
// use that order in every build and for both pixel types, so the 8-bit and the float paths do the
// same floating-point operations (integer-valued float images give bit-identical moments).
constexpr int kChunk = 32;
int Slot(int u, int w) {
  const int full = w / kChunk * kChunk;
  if (u >= full) return u;
  const int c = u % kChunk, base = u - c;
  const int lane = c / 8, within = c % 8;
  return base + (within < 4 ? 0 : 16) + lane * 4 + within % 4;
}

// The vertical pass over one tile of `rows` rows (see the file comment) into A ((n + 1) x w,
// row-major, slot order), overwritten. Generic version: exact for 8-bit and for integer-valued
// float images (sums of products < 2^53).
template <typename Pixel, typename Acc>
void VerticalPassGeneric(const Pixel* first_row, Eigen::Index stride, int rows, int w, int n,
                         Acc* A, std::vector<Acc>& natural) {
  natural.assign(static_cast<std::size_t>(n + 1) * w, Acc(0));
  for (int i = 0; i < rows; ++i) {
    const Pixel* r = first_row + i * stride;
    for (int l = 0; l <= std::min(n, i); ++l) {
      const Acc c = static_cast<Acc>(kBinom.c[i][l]);
      Acc* __restrict a = natural.data() + static_cast<std::size_t>(l) * w;
      for (int u = 0; u < w; ++u) a[u] += c * static_cast<Acc>(r[u]);
    }
  }
  for (int l = 0; l <= n; ++l) {
    const Acc* src = natural.data() + static_cast<std::size_t>(l) * w;
    Acc* dst = A + static_cast<std::size_t>(l) * w;
    for (int u = 0; u < w; ++u) dst[Slot(u, w)] = src[u];
  }
}

#if defined(__AVX512BW__)
// 8-bit, AVX-512: two rows x 32 columns per step, int16 x int16 -> int32 multiply-add pairs.
// N is the order as a compile-time constant, so that the 2 (N + 1) accumulators live in registers.
template <int N>
void VerticalPass8N(const std::uint8_t* first_row, Eigen::Index stride, int rows, int w,
                    std::int32_t* A, std::vector<std::int32_t>& scratch) {
  constexpr int n = N;
  const int full = w / kChunk * kChunk;
  const int pairs = (rows + 1) / 2;
  // coef[j][l] = C(2j, l) in the low and C(2j+1, l) in the high 16 bits (0 past the last row).
  std::int32_t coef[kTile / 2][13];
  for (int j = 0; j < pairs; ++j) {
    for (int l = 0; l <= n; ++l) {
      const int c0 = static_cast<int>(kBinom.c[2 * j][l]);
      const int c1 = 2 * j + 1 < rows ? static_cast<int>(kBinom.c[2 * j + 1][l]) : 0;
      coef[j][l] = static_cast<std::int32_t>((static_cast<std::uint32_t>(c1) << 16) |
                                             static_cast<std::uint32_t>(c0));
    }
  }
  for (int u0 = 0; u0 < full; u0 += kChunk) {
    __m512i lo[N + 1], hi[N + 1];
#pragma GCC unroll 16
    for (int l = 0; l <= n; ++l) lo[l] = hi[l] = _mm512_setzero_si512();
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
      for (int l = 0; l <= n; ++l) {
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
    for (int l = 0; l <= n; ++l) {
      std::int32_t* dst = A + static_cast<std::size_t>(l) * w + u0;
      _mm512_storeu_si512(dst, lo[l]);
      _mm512_storeu_si512(dst + 16, hi[l]);
    }
  }
  if (full < w) {  // the tail columns, natural order (Slot is the identity there)
    const int tw = w - full;
    scratch.assign(static_cast<std::size_t>(n + 1) * tw, 0);
    for (int i = 0; i < rows; ++i) {
      const std::uint8_t* r = first_row + i * stride + full;
      for (int l = 0; l <= std::min(n, i); ++l) {
        const std::int32_t c = static_cast<std::int32_t>(kBinom.c[i][l]);
        for (int u = 0; u < tw; ++u) scratch[l * tw + u] += c * r[u];
      }
    }
    for (int l = 0; l <= n; ++l)
      std::copy_n(scratch.data() + l * tw, tw, A + static_cast<std::size_t>(l) * w + full);
  }
}

template <int... Ns>
void VerticalPass8Dispatch(std::integer_sequence<int, Ns...>, const std::uint8_t* first_row,
                           Eigen::Index stride, int rows, int w, int n, std::int32_t* A,
                           std::vector<std::int32_t>& scratch) {
  using Fn = void (*)(const std::uint8_t*, Eigen::Index, int, int, std::int32_t*,
                      std::vector<std::int32_t>&);
  static constexpr Fn kFns[] = {&VerticalPass8N<Ns>...};
  kFns[n](first_row, stride, rows, w, A, scratch);
}

void VerticalPass8(const std::uint8_t* first_row, Eigen::Index stride, int rows, int w, int n,
                   std::int32_t* A, std::vector<std::int32_t>& scratch) {
  VerticalPass8Dispatch(std::make_integer_sequence<int, 13>{}, first_row, stride, rows, w, n, A,
                        scratch);
}
#else
void VerticalPass8(const std::uint8_t* first_row, Eigen::Index stride, int rows, int w, int n,
                   std::int32_t* A, std::vector<std::int32_t>& scratch) {
  VerticalPassGeneric(first_row, stride, rows, w, n, A, scratch);
}
#endif

void VerticalPass(const std::uint8_t* first_row, Eigen::Index stride, int rows, int w, int n,
                  std::int32_t* A, std::vector<std::int32_t>& scratch) {
  VerticalPass8(first_row, stride, rows, w, n, A, scratch);
}
void VerticalPass(const float* first_row, Eigen::Index stride, int rows, int w, int n, double* A,
                  std::vector<double>& scratch) {
  VerticalPassGeneric(first_row, stride, rows, w, n, A, scratch);
}

#if defined(__AVX512F__)
inline __m512d Load8(const std::int32_t* a) {
  return _mm512_cvtepi32_pd(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(a)));
}
inline __m512d Load8(const double* a) { return _mm512_loadu_pd(a); }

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
    double g = _mm512_reduce_add_pd(acc[p]);
    for (int u = w8; u < w; ++u) g = std::fma(X[p * w + u], static_cast<double>(a[u]), g);
    G[p] = g;
  }
}
template <typename Acc, int... Ns>
void HorizontalDispatch(std::integer_sequence<int, Ns...>, int np, const Acc* a, const double* X,
                        int w, double* G) {
  using Fn = void (*)(const Acc*, const double*, int, double*);
  static constexpr Fn kFns[] = {&HorizontalN<Ns + 1, Acc>...};
  kFns[np - 1](a, X, w, G);
}
template <typename Acc>
void Horizontal(int np, const Acc* a, const double* X, int w, double* G) {
  HorizontalDispatch<Acc>(std::make_integer_sequence<int, 13>{}, np, a, X, w, G);
}
#endif

template <typename Image, typename Acc>
Moments ComputeTiled(const Image& image, const Intrinsics& k, const MomentOptions& opt) {
  const Roi roi = CheckedRoi(image, k, opt);
  const int w = roi.u1 - roi.u0, h = roi.v1 - roi.v0, n = opt.order;
  // X(p, Slot(u)) = x_u^p, p-major so that each power is a contiguous row.
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> X(n + 1, w);
  for (int u = 0; u < w; ++u) {
    const double x = k.x(roi.u0 + u);
    double xp = 1;
    for (int p = 0; p <= n; ++p, xp *= x) X(p, Slot(u, w)) = xp;
  }
  std::vector<Acc> A(static_cast<std::size_t>(n + 1) * w), scratch;
  Eigen::Matrix<double, 1, Eigen::Dynamic> Ad(w);
  Eigen::MatrixXd G(n + 1, n + 1), U(n + 1, n + 1);
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + 1, n + 1);  // M(q, p)
  const double hy = 1.0 / k.fy;
  const Eigen::Index stride = image.cols();
  for (int t = 0; t < h; t += kTile) {
    const int rows = std::min(kTile, h - t);
    VerticalPass(image.data() + (roi.v0 + t) * stride + roi.u0, stride, rows, w, n, A.data(),
                 scratch);
    // Horizontal: G(p, l) = sum_u x^p A_l(u), p + l <= n.
    const int lmax = std::min(n, rows - 1);
    for (int l = 0; l <= lmax; ++l) {
      const Acc* a = A.data() + static_cast<std::size_t>(l) * w;
#if defined(__AVX512F__)
      // All powers p <= n - l in one sweep over A_l: one conversion, n - l + 1 FMAs per 8 columns.
      Horizontal(n - l + 1, a, X.data(), w, &G(0, l));
#else
      for (int u = 0; u < w; ++u) Ad(u) = static_cast<double>(a[u]);
      for (int p = 0; p + l <= n; ++p) G(p, l) = X.row(p).dot(Ad);
#endif
    }
    // Back to powers of y: U(q, l) = sum_{r=l..q} C(q,r) Y^(q-r) h^r S2(r,l) l!.
    const double Y = k.y(roi.v0 + t);
    double Ypow[13], hpow[13];
    Ypow[0] = hpow[0] = 1;
    for (int r = 1; r <= n; ++r) Ypow[r] = Ypow[r - 1] * Y, hpow[r] = hpow[r - 1] * hy;
    for (int q = 0; q <= n; ++q) {
      for (int l = 0; l <= std::min(q, lmax); ++l) {
        double s = 0;
        for (int r = l; r <= q; ++r) s += kBinom.c[q][r] * Ypow[q - r] * hpow[r] * kSurj.s[r][l];
        U(q, l) = s;
      }
    }
    for (int q = 0; q <= n; ++q) {
      for (int p = 0; p + q <= n; ++p) {
        double s = 0;
        for (int l = 0; l <= std::min(q, lmax); ++l) s += U(q, l) * G(p, l);
        M(q, p) += s;
      }
    }
  }
  return Finish(M, k, opt);
}

}  // namespace

Moments ComputeMoments(const Gray8Image& image, const Intrinsics& k, const MomentOptions& opt) {
  return ComputeTiled<Gray8Image, std::int32_t>(image, k, opt);
}

Moments ComputeMoments(const GrayImage& image, const Intrinsics& k, const MomentOptions& opt) {
  return ComputeTiled<GrayImage, double>(image, k, opt);
}

}  // namespace pmvs
