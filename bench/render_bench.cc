// Render cost at 640x480 without MSAA: (a) the bare MuJoCo loop (mjv_updateScene + mjr_render +
// mjr_readPixels) and (b) the pmvs pipeline (the same plus row flip and gray conversion), with
// and without the metric depth of the same render.
// The backend comes from PMVS_GL (osmesa or egl): MuJoCo binds its GL functions once per
// process, so run the binary once per backend (docs/testbed.md). LP_NUM_THREADS is set to 2
// unless the caller set it (gl_context.h); the value used is reported in the counters.
#include <cstdlib>
#include <memory>

#include <benchmark/benchmark.h>

#include "io/share_dir.h"
#include "render/renderer.h"
#include "robot/inverse_kinematics.h"
#include "robot/camera_pose.h"
#include "robot/scene_loader.h"

namespace pmvs {
namespace {

struct Setup {
  Scene scene;
  std::unique_ptr<Renderer> renderer;
  Setup() {
    SceneOptions so;
    so.scene_path = ShareFile("models/scene_plane.xml");
    scene = LoadScene(so);
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = MujocoToCvRotation();
    pose.translation() = Eigen::Vector3d(0, 0, 0.8);
    PlaceCamera(scene.model.get(), scene.data.get(), scene.site_id, pose);
    RenderOptions ro;
    ro.width = 640;
    ro.height = 480;
    ro.msaa = 0;
    ro.backend = ResolveGlBackend("");
    renderer = std::make_unique<Renderer>(scene.model.get(), ro);
  }
};

Setup& Shared() {
  static Setup setup;
  return setup;
}

void Label(benchmark::State& state) {
  const char* lp = std::getenv("LP_NUM_THREADS");
  state.SetLabel(Shared().renderer->gl().description() + ", LP_NUM_THREADS=" + (lp ? lp : "unset"));
}

void BM_BareMujocoLoop(benchmark::State& state) {
  Setup& s = Shared();
  std::vector<unsigned char> rgb(3 * 640 * 480);
  for (auto _ : state) {
    s.renderer->RenderRaw(s.scene.data.get(), s.scene.camera_id, rgb.data(), nullptr);
    benchmark::DoNotOptimize(rgb.data());
  }
  Label(state);
}

void BM_PipelineGray(benchmark::State& state) {
  Setup& s = Shared();
  for (auto _ : state) {
    GrayImage g = s.renderer->RenderGray(s.scene.data.get(), s.scene.camera_id);
    benchmark::DoNotOptimize(g.data());
  }
  Label(state);
}

// The same with the metric depth from the same render (servo.depth, docs/domain.md "Depth"):
// MuJoCo's depth buffer read back and converted to metres.
void BM_PipelineGrayDepth(benchmark::State& state) {
  Setup& s = Shared();
  GrayImage g;
  DepthImage d;
  for (auto _ : state) {
    s.renderer->RenderGrayDepth(s.scene.data.get(), s.scene.camera_id, &g, &d);
    benchmark::DoNotOptimize(d.data());
  }
  Label(state);
}

void BM_PipelineRgbThenGray(benchmark::State& state) {
  Setup& s = Shared();
  for (auto _ : state) {
    GrayImage g = RgbToGray(s.renderer->RenderRgb(s.scene.data.get(), s.scene.camera_id));
    benchmark::DoNotOptimize(g.data());
  }
  Label(state);
}

BENCHMARK(BM_BareMujocoLoop)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly();
BENCHMARK(BM_PipelineGray)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly();
BENCHMARK(BM_PipelineGrayDepth)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly();
BENCHMARK(BM_PipelineRgbThenGray)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly();

}  // namespace
}  // namespace pmvs

int main(int argc, char** argv) {
  setenv("LP_NUM_THREADS", "2", 0);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  return 0;
}
