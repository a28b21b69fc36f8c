// The ray-cast plant's render at 640x480 (docs/benchmarks.md, "The ray-cast renderer"): the fast
// plane raster (core/plane_raster.h, mipmaps) with 2 x 2 sub-samples on one thread for each
// instruction set and on two threads, and with one sample per pixel (the plant's default, as
// MuJoCo samples), the double-precision reference warp (2 x 2)
// (core/plane_warp.h, 2 x 2), and ViSP 3.5's vpImageSimulator (bilinear, one sample per pixel)
// on the same texture from the same pose: the paper's desired view, Z* = 0.8 m, turned 10 deg.
// The MuJoCo + OSMesa render of the same view is render_bench's BM_PipelineGray.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "core/plane_raster.h"
#include "core/plane_warp.h"
#include "core/simd_dispatch.h"
#include "io/image_io.h"
#include "io/share_dir.h"

#if defined(PMVS_HAVE_VISP)
#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpImage.h>
#include <visp3/robot/vpImageSimulator.h>
#endif

namespace pmvs {
namespace {

constexpr int kWidth = 640, kHeight = 480;
constexpr double kTargetWidth = 0.4;

struct Setup {
  GrayImage texture = RgbToGray(ReadTexturePng(ShareFile("textures/natural.png")));
  Intrinsics k;
  Eigen::Isometry3d c_T_o = Eigen::Isometry3d::Identity();
  Setup() {
    k.fy = 0.5 * kHeight / std::tan(22.5 * M_PI / 180);
    k.fx = k.fy;
    k.cx = 0.5 * (kWidth - 1);
    k.cy = 0.5 * (kHeight - 1);
    c_T_o.linear() = Eigen::AngleAxisd(10 * M_PI / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    c_T_o.translation() = Eigen::Vector3d(0, 0, 0.8);
  }
};

Setup& Shared() {
  static Setup setup;
  return setup;
}

void BM_PlaneRaster(benchmark::State& state) {
  Setup& s = Shared();
  const PlaneRaster raster(s.texture, kTargetWidth);
  const std::vector<SimdPath> paths = SupportedSimdPaths();
  const int path_index = static_cast<int>(state.range(0));
  if (path_index >= static_cast<int>(paths.size())) {
    state.SkipWithError("this CPU cannot run that instruction set");
    return;
  }
  PlaneRasterOptions o;
  o.width = kWidth;
  o.height = kHeight;
  o.simd = paths[path_index];
  o.threads = static_cast<int>(state.range(1));
  o.supersample = static_cast<int>(state.range(2));
  GrayImage image;
  for (auto _ : state) {
    raster.Render(s.c_T_o, s.k, o, &image);
    benchmark::DoNotOptimize(image.data());
  }
  const std::string n = std::to_string(o.supersample);
  state.SetLabel(std::string(SimdPathName(*o.simd)) + ", " + std::to_string(o.threads) +
                 " thread(s), " + n + " x " + n + " sub-samples, mipmaps");
}

void BM_PlaneRasterWithDepth(benchmark::State& state) {
  Setup& s = Shared();
  const PlaneRaster raster(s.texture, kTargetWidth);
  PlaneRasterOptions o;
  o.width = kWidth;
  o.height = kHeight;
  GrayImage image;
  DepthImage depth;
  for (auto _ : state) {
    raster.Render(s.c_T_o, s.k, o, &image, &depth);
    benchmark::DoNotOptimize(depth.data());
  }
  state.SetLabel(std::string(SimdPathName(ActiveSimdPath())) +
                 ", 1 thread, 2 x 2 sub-samples, image and depth");
}

void BM_ReferenceWarp(benchmark::State& state) {
  Setup& s = Shared();
  PlaneWarpOptions o;
  o.width = kWidth;
  o.height = kHeight;
  o.supersample = 2;
  for (auto _ : state) {
    GrayImage g = WarpPlane(s.texture, kTargetWidth, s.c_T_o, s.k, o);
    benchmark::DoNotOptimize(g.data());
  }
  state.SetLabel("core/plane_warp, double, 2 x 2 supersampling");
}

BENCHMARK(BM_PlaneRaster)
    ->ArgsProduct({{0, 1, 2}, {1}, {2}})
    ->Args({2, 2, 2})
    ->Args({2, 1, 1})
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly();
BENCHMARK(BM_PlaneRasterWithDepth)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly();
BENCHMARK(BM_ReferenceWarp)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly();

#if defined(PMVS_HAVE_VISP)
void BM_VispImageSimulator(benchmark::State& state) {
  Setup& s = Shared();
  vpImage<unsigned char> tex(static_cast<unsigned>(s.texture.rows()),
                             static_cast<unsigned>(s.texture.cols()));
  for (int v = 0; v < s.texture.rows(); ++v)
    for (int u = 0; u < s.texture.cols(); ++u)
      tex[v][u] = static_cast<unsigned char>(std::lround(std::clamp(s.texture(v, u), 0.0f, 255.0f)));
  const double w = kTargetWidth, h = kTargetWidth * s.texture.rows() / s.texture.cols();
  const double xy[4][2] = {{-w / 2, -h / 2}, {w / 2, -h / 2}, {w / 2, h / 2}, {-w / 2, h / 2}};
  vpColVector X[4];
  for (int i = 0; i < 4; ++i) {
    X[i].resize(3);
    X[i][0] = xy[i][0], X[i][1] = xy[i][1], X[i][2] = 0;
  }
  vpImageSimulator sim;
  sim.setInterpolationType(vpImageSimulator::BILINEAR_INTERPOLATION);
  sim.init(tex, X);
  vpCameraParameters cam;
  cam.initPersProjWithoutDistortion(s.k.fx, s.k.fy, s.k.cx, s.k.cy);
  vpHomogeneousMatrix cMo;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) cMo[r][c] = s.c_T_o.linear()(r, c);
    cMo[r][3] = s.c_T_o.translation()(r);
  }
  vpImage<unsigned char> I(kHeight, kWidth);
  for (auto _ : state) {
    I = 0;
    sim.setCameraPosition(cMo);
    sim.getImage(I, cam);
    benchmark::DoNotOptimize(I.bitmap);
  }
  state.SetLabel("ViSP 3.5 vpImageSimulator, bilinear, 1 sample per pixel");
}
BENCHMARK(BM_VispImageSimulator)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly();
#endif

}  // namespace
}  // namespace pmvs

BENCHMARK_MAIN();
