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
// The vertical and horizontal passes are the kernels of moment_kernels.h (scalar, AVX2, AVX-512),
// chosen at start-up (core/simd_dispatch.h); this file, built for the baseline, does the rest.
#include "moments/moments.h"

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "core/error.h"
#include "moments/moment_kernels.h"

namespace pmvs {
namespace {

using moment_kernels::kTile;
using moment_kernels::KernelSet;
using moment_kernels::Slot;

template <typename Image>
Roi CheckedRoi(const Image& image, const Intrinsics& k, const MomentOptions& opt) {
  if (image.rows() == 0 || image.cols() == 0) {
    throw InputError("moments: the image is empty (0 pixels)");
  }
  if (opt.order < 0 || opt.order > moment_kernels::kMaxOrder) {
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

// Binomial coefficients C(a, b) for a, b <= 16 (exact in double).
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

const KernelSet& KernelsFor(SimdPath path) {
  switch (path) {
#if defined(PMVS_X86_KERNELS)
    case SimdPath::kAvx2: return moment_kernels::kAvx2Kernels;
    case SimdPath::kAvx512Bw: return moment_kernels::kAvx512BwKernels;
    case SimdPath::kAvx512Vnni: return moment_kernels::kAvx512VnniKernels;
#endif
    default: return moment_kernels::kScalarKernels;
  }
}

SimdPath CheckedPath(SimdPath path) {
  for (SimdPath p : SupportedSimdPaths()) {
    if (p == path) return path;
  }
  throw InputError(std::string("moments: this CPU cannot run the ") + SimdPathName(path) +
                   " kernels");
}

// The kernels of one pixel type (moment_kernels.h).
void VerticalPass(const KernelSet& ks, const std::uint8_t* first_row, Eigen::Index stride,
                  int rows, int w, int n, std::int32_t* A, std::int32_t* scratch) {
  ks.vertical8(first_row, stride, rows, w, n, A, scratch);
}
void VerticalPass(const KernelSet& ks, const float* first_row, Eigen::Index stride, int rows,
                  int w, int n, double* A, double* scratch) {
  ks.vertical_f(first_row, stride, rows, w, n, A, scratch);
}
void Horizontal(const KernelSet& ks, int np, const std::int32_t* a, const double* X, int w,
                double* G) {
  ks.horizontal8(np, a, X, w, G);
}
void Horizontal(const KernelSet& ks, int np, const double* a, const double* X, int w, double* G) {
  ks.horizontal_f(np, a, X, w, G);
}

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
  const KernelSet& ks =
      KernelsFor(opt.simd ? CheckedPath(*opt.simd) : ActiveSimdPath());
  std::vector<Acc> A(static_cast<std::size_t>(n + 1) * w), scratch(A.size());
  Eigen::MatrixXd G(n + 1, n + 1), U(n + 1, n + 1);
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + 1, n + 1);  // M(q, p)
  const double hy = 1.0 / k.fy;
  const Eigen::Index stride = image.cols();
  for (int t = 0; t < h; t += kTile) {
    const int rows = std::min(kTile, h - t);
    VerticalPass(ks, image.data() + (roi.v0 + t) * stride + roi.u0, stride, rows, w, n, A.data(),
                 scratch.data());
    // Horizontal: G(p, l) = sum_u x^p A_l(u), p + l <= n.
    const int lmax = std::min(n, rows - 1);
    for (int l = 0; l <= lmax; ++l) {
      const Acc* a = A.data() + static_cast<std::size_t>(l) * w;
      // All powers p <= n - l in one sweep over A_l: one conversion, n - l + 1 FMAs per 8 columns.
      Horizontal(ks, n - l + 1, a, X.data(), w, &G(0, l));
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

Moments ComputeMoments(const Gray8View& image, const Intrinsics& k, const MomentOptions& opt) {
  return ComputeTiled<Gray8View, std::int32_t>(image, k, opt);
}

Moments ComputeMoments(const GrayImage& image, const Intrinsics& k, const MomentOptions& opt) {
  return ComputeTiled<GrayImage, double>(image, k, opt);
}

}  // namespace pmvs
