// The per-frame step of the servo laws at 640x480 (ServoLaw::Step on one image, after Teach), in
// one run: moments, pure luminance, photometric Gaussian mixtures (fixed spread; extended at its
// first spread and at its final one) and discrete orthogonal moments (each family, at the order
// of this image's error and at the top order 8), each at its
// reference tuning (docs/direct_laws.md, "Reference tuning"). The images are ray-cast
// (core/plane_warp.h) from the default scenario: natural.png, 0.4 m at Z* = 0.8 m, fovy 45 deg;
// the current pose is the desired one moved by dT = [2, -1.5, 8] cm, dR = [3, -2, 6] deg.
// Also the extended mixture's Jacobian refresh (once per 10 % change of the spread) and its
// first step, which computes it. Target (docs/benchmarks.md): each new law's step at most twice
// the luminance law's. With a depth per pixel (servo.depth, docs/domain.md "Depth"): each
// interaction matrix from the plane and from the plane's depth image (interaction/LAW/plane and
// /depth_map: luminance's L, the mixture's jet, dom's L, the moments' jets by eq. (29) and dense),
// and the laws' steps with servo.depth current (the frame's depth image, L made every frame).
#include <memory>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "control/servo_law.h"
#include "core/plane_warp.h"
#include "core/pose.h"
#include "features/dense_moment_jets.h"
#include "features/gaussian_mixture.h"
#include "features/luminance.h"
#include "features/orthogonal_moments.h"
#include "moments/moment_jets.h"
#include "moments/moments.h"
#include "io/image_io.h"
#include "io/share_dir.h"
#include "scenario/scenario.h"
#include "scenario/scenario_poses.h"

namespace pmvs {
namespace {

struct Images {
  Scenario sc = LoadDefaultScenario();
  Intrinsics k;
  Plane plane;
  GrayImage desired, current;
  DepthImage desired_depth, current_depth;  // the plane's Z at each pixel
  Images() {
    const double fy = (sc.camera.height / 2.0) / std::tan(sc.camera.fovy_deg * M_PI / 360);
    k = Intrinsics{fy, fy, (sc.camera.width - 1) / 2.0, (sc.camera.height - 1) / 2.0};
    const GrayImage tex = ReadGrayImage(sc.texture);
    PlaneWarpOptions o;
    o.width = sc.camera.width;
    o.height = sc.camera.height;
    o.supersample = 1;
    const Eigen::Isometry3d d = DesiredTargetPose(sc);
    Eigen::Isometry3d c = Eigen::Isometry3d::Identity();
    c.linear() = RotationXYZ(3 * M_PI / 180, -2 * M_PI / 180, 6 * M_PI / 180) * d.linear();
    c.translation() = d.translation() + Eigen::Vector3d(0.02, -0.015, 0.08);
    desired = WarpPlane(tex, sc.target.size_m, d, k, o);
    current = WarpPlane(tex, sc.target.size_m, c, k, o);
    plane = PlaneFromPose(d);
    desired_depth = Depth(plane);
    current_depth = Depth(PlaneFromPose(c));
  }
  DepthImage Depth(const Plane& p) const {
    DepthImage Z(sc.camera.height, sc.camera.width);
    for (int v = 0; v < Z.rows(); ++v)
      for (int u = 0; u < Z.cols(); ++u) Z(v, u) = static_cast<float>(1 / p.InverseDepth(k.x(u), k.y(v)));
    return Z;
  }
};

const Images& Shared() {
  static const Images im;
  return im;
}

void BM_LawStep(benchmark::State& state, std::vector<std::string> sets) {
  const Images& im = Shared();
  const Scenario sc = LoadDefaultScenario(sets);
  std::unique_ptr<ServoLaw> law = MakeServoLaw(sc.servo);
  law->Teach(im.desired, im.k, TaughtDepth(im.plane, &im.desired_depth));
  ServoFrame f;
  f.image = &im.current;
  f.k = im.k;
  f.true_plane = PlaneFromPose(Eigen::Isometry3d::Identity());
  f.depth = &im.current_depth;
  law->Step(f);  // the first frame (the extended mixture computes its Jacobian there)
  for (auto _ : state) {
    const ServoCommand c = law->Step(f);  // f.t fixed: the spread stays where it is
    benchmark::DoNotOptimize(c.v);
  }
  state.SetLabel(sc.servo.law);
}

// The extended mixture's first step: the Jacobian at the first spread, then the step.
void BM_PgmFirstStep(benchmark::State& state) {
  const Images& im = Shared();
  const Scenario sc = LoadDefaultScenario({"servo.law=pgm"});
  for (auto _ : state) {
    state.PauseTiming();
    std::unique_ptr<ServoLaw> law = MakeServoLaw(sc.servo);
    law->Teach(im.desired, im.k, im.plane);
    ServoFrame f;
    f.image = &im.current;
    f.k = im.k;
    state.ResumeTiming();
    const ServoCommand c = law->Step(f);
    benchmark::DoNotOptimize(c.v);
  }
}
BENCHMARK(BM_PgmFirstStep)->Name("pgm_extended_first_step")->Unit(benchmark::kMillisecond);

// One refresh of the mixture's Jacobian (G, dG/dlambda, L_G) at a spread, on its grid.
void BM_MixtureJet(benchmark::State& state) {
  const Images& im = Shared();
  const double lambda = state.range(0);
  const MixtureGrid g = MakeMixtureGrid(640, 480, 10, MixtureGridStep(lambda));
  MixtureWorkspace ws;  // reused, as the law does
  for (auto _ : state) {
    const MixtureJet j = ComputeMixtureJet(im.desired, im.k, im.plane, lambda, g, ws);
    benchmark::DoNotOptimize(j.L.data());
  }
}
BENCHMARK(BM_MixtureJet)->Name("pgm_jacobian_refresh/lambda_px")->Arg(6)->Arg(30)->Unit(benchmark::kMillisecond);

// One interaction matrix of the desired image, from the plane or from its depth image.
template <class F>
void BM_Interaction(benchmark::State& state, F f) {
  const Images& im = Shared();
  for (auto _ : state) benchmark::DoNotOptimize(f(im, state.range(0) == 1));
}

const bool kInteractions = [] {
  auto reg = [](const std::string& name, auto f) {
    for (int map = 0; map < 2; ++map) {
      benchmark::RegisterBenchmark(("interaction/" + name + (map ? "/depth_map" : "/plane")).c_str(),
                                   BM_Interaction<decltype(f)>, f)
          ->Arg(map)->Unit(benchmark::kMillisecond);
    }
  };
  reg("luminance", [](const Images& im, bool map) {
    return map ? ComputeLuminance(im.desired, im.k, InverseDepth(im.desired_depth), 10).L.sum()
               : ComputeLuminance(im.desired, im.k, im.plane, 10).L.sum();
  });
  reg("pgm", [](const Images& im, bool map) {
    static const MixtureGrid g = MakeMixtureGrid(640, 480, 10, MixtureGridStep(6.4));
    static MixtureWorkspace ws;
    return map ? ComputeMixtureJet(im.desired, im.k, InverseDepth(im.desired_depth), 6.4, g, ws).L.sum()
               : ComputeMixtureJet(im.desired, im.k, im.plane, 6.4, g, ws).L.sum();
  });
  reg("dom_hahn_order8", [](const Images& im, bool map) {
    static const DomGrid g = MakeDomGrid(640, 480, 10);
    static const DomBasis basis = [] {
      const Images& i = Shared();
      DomAxisParameters qx, qy;
      const DomImageStats st = ComputeDomImageStats(i.desired, g);
      PlaceDomParameters(DomFamily::kHahn, st, st, g, qx, qy);
      return MakeDomBasis(DomFamily::kHahn, g, 10, qx, qy);
    }();
    // Both forms need the gradient's projection, as the law computes it for L.
    const DomProjection p = ProjectDom(im.desired, im.k, basis, true);
    if (map) return DomInteractionPerPixel(im.desired, p, im.k, basis, InverseDepth(im.desired_depth), 8).sum();
    return DomInteraction(p, basis, im.k, im.plane, 8).sum();
  });
  reg("moments", [](const Images& im, bool map) {
    MomentOptions o;
    o.order = 4;
    const Moments m = ComputeMoments(im.desired, im.k, o);
    return map ? DenseMomentJets(m, im.desired, im.k, InverseDepth(im.desired_depth), 1 / 255.0, 3)(1, 1).L.sum()
               : ComputeMomentJets(m, im.plane)(1, 1).L.sum();
  });
  return true;
}();

const bool kRegistered = [] {
  const std::vector<std::pair<std::string, std::vector<std::string>>> laws = {
      {"moments", {"servo.law=moments"}},
      {"luminance", {"servo.law=luminance", "servo.luminance.gain=30"}},
      {"pgm_fixed", {"servo.law=pgm", "servo.pgm.spread=fixed"}},
      {"pgm_extended_at_first_spread", {"servo.law=pgm"}},
      {"pgm_extended_at_final_spread", {"servo.law=pgm", "servo.pgm.lambda_g_initial=0.01"}},
      {"dom_tchebichef", {"servo.law=dom", "servo.interaction=mean", "servo.dom.family=tchebichef"}},
      {"dom_krawtchouk", {"servo.law=dom", "servo.interaction=mean", "servo.dom.family=krawtchouk"}},
      {"dom_hahn", {"servo.law=dom", "servo.interaction=mean", "servo.dom.family=hahn"}},
      // At the top order, as near the goal (order_min = order_max = 8).
      {"dom_tchebichef_order8",
       {"servo.law=dom", "servo.interaction=mean", "servo.dom.family=tchebichef",
        "servo.dom.order_min=8"}},
      {"dom_krawtchouk_order8",
       {"servo.law=dom", "servo.interaction=mean", "servo.dom.family=krawtchouk",
        "servo.dom.order_min=8"}},
      {"dom_hahn_order8",
       {"servo.law=dom", "servo.interaction=mean", "servo.dom.family=hahn", "servo.dom.order_min=8"}},
  };
  for (const auto& [name, sets] : laws) {
    benchmark::RegisterBenchmark(("law_step/" + name).c_str(), BM_LawStep, sets)
        ->Unit(benchmark::kMillisecond);
  }
  // servo.depth mean: each image's L with its own depth map (docs/domain.md, "Depth"). The laws
  // whose L is the desired image's alone (luminance; moments at its default interaction) make it
  // once at teach, so their step is the plane's; moments_mean_interaction makes the current
  // image's L in the dense form at every frame, pgm and dom (mean interaction) too.
  std::vector<std::pair<std::string, std::vector<std::string>>> depth_laws = laws;
  depth_laws.push_back({"moments_mean_interaction", {"servo.law=moments", "servo.interaction=mean"}});
  for (const auto& [name, sets] : depth_laws) {
    if (name.find("order8") != std::string::npos || name.find("first") != std::string::npos) continue;
    std::vector<std::string> depth = sets;
    depth.push_back("servo.depth=mean");
    benchmark::RegisterBenchmark(("law_step_depth_mean/" + name).c_str(), BM_LawStep, depth)
        ->Unit(benchmark::kMillisecond);
  }

  return true;
}();

}  // namespace
}  // namespace pmvs

BENCHMARK_MAIN();
