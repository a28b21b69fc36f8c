// Raw photometric moments of one 640x480 8-bit image: pmvs ComputeMoments (orders 3..6) against
// OpenCV's cv::moments (order 3, binaryImage = false, the same bytes) and ViSP 3.5's photometric
// vpMomentObject::fromImage (DENSE_FULL_OBJECT, orders 3..6), in the same run.
// Targets (docs/benchmarks.md): pmvs order 5 <= cv::moments order 3, and >= 50x faster than ViSP.
// Run: scripts/bench (results in docs/benchmarks.md).
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

#include <benchmark/benchmark.h>
#include <opencv2/imgproc.hpp>

#include "core/dark_background.h"
#include "core/error.h"
#include "core/image.h"
#include "core/intrinsics.h"
#include "moments/moments.h"
#include "core/simd_dispatch.h"

#ifdef PMVS_HAVE_VISP
#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpImage.h>
#include <visp3/core/vpMomentObject.h>
#endif

namespace {

constexpr int kW = 640, kH = 480;
const pmvs::Intrinsics kK{554.3, 554.3, 319.5, 239.5};

// A smooth random image: a few Gaussian blobs plus uniform noise, every byte varied (no zero
// runs that a kernel could skip).
const pmvs::Gray8Image& Image() {
  static const pmvs::Gray8Image img = [] {
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> U(0, 1);
    struct B { double u, v, s, a; } blobs[6];
    for (B& b : blobs) b = {U(rng) * kW, U(rng) * kH, 40 + 80 * U(rng), 60 + 120 * U(rng)};
    pmvs::Gray8Image g(kH, kW);
    for (int v = 0; v < kH; ++v) {
      for (int u = 0; u < kW; ++u) {
        double val = 30 * U(rng);
        for (const B& b : blobs) {
          const double d2 = (u - b.u) * (u - b.u) + (v - b.v) * (v - b.v);
          val += b.a * std::exp(-0.5 * d2 / (b.s * b.s));
        }
        g(v, u) = static_cast<std::uint8_t>(std::min(255.0, val));
      }
    }
    return g;
  }();
  return img;
}

void BM_PmvsMoments(benchmark::State& state) {
  const pmvs::Gray8Image& img = Image();
  pmvs::MomentOptions opt;
  opt.order = static_cast<int>(state.range(0));
  for (auto _ : state) {
    pmvs::Moments m = pmvs::ComputeMoments(img, kK, opt);
    benchmark::DoNotOptimize(m(0, 0));
  }
  state.SetItemsProcessed(state.iterations() * kW * kH);
}
BENCHMARK(BM_PmvsMoments)->Name("pmvs_ComputeMoments/order")->DenseRange(3, 6)->Unit(benchmark::kMicrosecond);

// Order 5 with each kernel set this CPU runs (core/simd_dispatch.h), forced per call; the
// benchmarks above use the one chosen at start-up (the context line "moment_kernels").
void BM_PmvsMomentsPath(benchmark::State& state, pmvs::SimdPath path) {
  const pmvs::Gray8Image& img = Image();
  pmvs::MomentOptions opt;
  opt.order = 5;
  opt.simd = path;
  for (auto _ : state) {
    pmvs::Moments m = pmvs::ComputeMoments(img, kK, opt);
    benchmark::DoNotOptimize(m(0, 0));
  }
  state.SetItemsProcessed(state.iterations() * kW * kH);
}
const bool kPathBenchmarks = [] {
  try {
    pmvs::ActiveSimdPath();
  } catch (const pmvs::InputError& e) {  // a bad PMVS_SIMD
    std::fprintf(stderr, "moments_bench: error: %s\n", e.what());
    std::exit(2);
  }
  for (pmvs::SimdPath p : pmvs::SupportedSimdPaths()) {
    benchmark::RegisterBenchmark(
        (std::string("pmvs_ComputeMoments_kernels/order5/") + pmvs::SimdPathName(p)).c_str(),
        BM_PmvsMomentsPath, p)
        ->Unit(benchmark::kMicrosecond);
  }
  benchmark::AddCustomContext("moment_kernels", pmvs::SimdPathName(pmvs::ActiveSimdPath()));
  return true;
}();

// servo.moments.black_level's cost (core/dark_background.h): the 5 x 5 mask on the same image as float,
// then the moments of the masked, non-integer image (the double path), against the same float
// image unmasked (integer-valued: the same path).
const pmvs::GrayImage& FloatImage() {
  static const pmvs::GrayImage img = Image().cast<float>();
  return img;
}
void BM_MaskDarkBackground(benchmark::State& state) {
  for (auto _ : state) {
    pmvs::GrayImage m = pmvs::MaskDarkBackground(FloatImage(), 8.0);
    benchmark::DoNotOptimize(m.data());
  }
  state.SetItemsProcessed(state.iterations() * kW * kH);
}
BENCHMARK(BM_MaskDarkBackground)->Name("pmvs_MaskDarkBackground/level/8")->Unit(benchmark::kMicrosecond);
void BM_PmvsMomentsFloat(benchmark::State& state) {
  const pmvs::GrayImage img =
      state.range(0) ? pmvs::MaskDarkBackground(FloatImage(), 8.0) : FloatImage();
  pmvs::MomentOptions opt;
  opt.order = 5;
  for (auto _ : state) {
    pmvs::Moments m = pmvs::ComputeMoments(img, kK, opt);
    benchmark::DoNotOptimize(m(0, 0));
  }
  state.SetItemsProcessed(state.iterations() * kW * kH);
}
BENCHMARK(BM_PmvsMomentsFloat)->Name("pmvs_ComputeMoments_float/order5/masked")->DenseRange(0, 1)->Unit(benchmark::kMicrosecond);

void BM_OpenCvMoments(benchmark::State& state) {
  const pmvs::Gray8Image& img = Image();
  // The same bytes, not copied: Gray8Image is row-major and contiguous.
  const cv::Mat mat(kH, kW, CV_8UC1, const_cast<std::uint8_t*>(img.data()));
  for (auto _ : state) {
    cv::Moments m = cv::moments(mat, /*binaryImage=*/false);
    benchmark::DoNotOptimize(m.m00);
  }
  state.SetItemsProcessed(state.iterations() * kW * kH);
}
BENCHMARK(BM_OpenCvMoments)->Name("cv_moments/order/3")->Unit(benchmark::kMicrosecond);

#ifdef PMVS_HAVE_VISP
void BM_VispMoments(benchmark::State& state) {
  const pmvs::Gray8Image& img = Image();
  vpImage<unsigned char> I(kH, kW);
  for (int v = 0; v < kH; ++v)
    for (int u = 0; u < kW; ++u) I[v][u] = img(v, u);
  const vpCameraParameters cam(kK.fx, kK.fy, kK.cx, kK.cy);
  vpMomentObject obj(static_cast<unsigned>(state.range(0)));
  obj.setType(vpMomentObject::DENSE_FULL_OBJECT);
  for (auto _ : state) {
    obj.fromImage(I, cam, vpMomentObject::BLACK, true);
    benchmark::DoNotOptimize(obj.get(0, 0));
  }
  state.SetItemsProcessed(state.iterations() * kW * kH);
}
BENCHMARK(BM_VispMoments)->Name("visp_fromImage/order")->DenseRange(3, 6)->Unit(benchmark::kMicrosecond);
#endif

}  // namespace

BENCHMARK_MAIN();
