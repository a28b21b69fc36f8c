// Robustness (docs/robustness.md): the perturbation mechanisms (src/perturb) on the rendered scene,
// and the servo runs of scenarios/robustness that physics lets us predict:
//   a global lighting gain k between teach and run moves the converged camera along the optical
//   axis only, to sqrt(k) Z* (m00 scales by k and by 1/Z^2; xg, yg and the normalised invariants do
//   not change); occluders that leave the view before convergence leave the final error unchanged;
//   noise of 5 gray levels still converges to within 2 mm (with servo.moments.black_level, the dark-background
//   mask).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.h"
#include "loop/servo_run.h"
#include "perturb/perturbation_engine.h"
#include "plant/mujoco_plant.h"
#include "run_support.h"
#include "scenario/scenario.h"
#include "scenario/scenario_poses.h"
#include "test_support.h"

namespace pmvs {
namespace {

Scenario Load(const std::string& name, std::vector<std::string> sets = {}) {
  return LoadScenario(test::SourcePath("scenarios/robustness/" + name + ".yaml"), sets);
}

using Outcome = test::RunOutcome;

// The feature error can stall at ~1e-5, above the 1e-6 tolerance, where 8-bit rendering leaves no
// gradient; the run then settles, or ends at max_iterations at the goal. A perturbation that
// moves the goal (a lighting gain) comes to rest off the true goal pose: settled_off_goal. Any of
// these counts as having arrived where the perturbation puts it; the tests check where.
bool Arrived(const std::string& status) {
  return status == "converged" || status == "settled" || status == "settled_off_goal" ||
         status == "max_iterations";
}

Outcome RunScenario(const Scenario& s) { return test::RunQuiet(s, "robustness"); }

// A world at the desired pose of scenario s, with its engine, for the mechanism tests.
struct Bench {
  explicit Bench(const Scenario& sc) : s(sc), world(CreateServoWorld(s)) {
    engine = MakePerturbationEngine(s.perturbations, PerturbationContextOf(s), &world->perturbed);
    world->PlaceCamera(world->world_T_target * DesiredTargetPose(s).inverse());
  }
  GrayImage Teach() {
    engine->ApplyTeach(&world->perturbed);
    return world->RenderGray();
  }
  GrayImage At(double t) {
    engine->ApplyWorld(&world->perturbed, t);
    return world->RenderGray();
  }
  Scenario s;
  std::unique_ptr<ServoWorld> world;
  std::unique_ptr<PerturbationEngine> engine;
};

// ---- mechanisms ----

TEST(Lighting, RenderIsLinearInTheLightGains) {
  // Diffuse-only lights and no headlight (models/scene_plane.xml): every pixel scales with a
  // global gain, up to the 8-bit rounding of the framebuffer.
  Bench b(Load("light_gain_1.30"));
  const GrayImage teach = b.Teach();  // gain 0.7
  const GrayImage run = b.At(0.0);    // gain 0.91
  ASSERT_GT(teach.maxCoeff(), 50);
  EXPECT_LT(run.maxCoeff(), 250) << "clipping: keep the gains low";
  const double ratio = run.sum() / teach.sum();
  EXPECT_NEAR(ratio, 1.3, 0.01);
  // Pixel-wise: run = 1.3 teach within the rounding of both images.
  EXPECT_LT((run - 1.3f * teach).abs().maxCoeff(), 2.0f);
  // Zero gain: nothing else (no global ambient, no emission) lights the target.
  Bench dark(Load("baseline", {"perturbations.lighting=[{light: all, diffuse: 0, ambient: 0, "
                               "specular: 0}]"}));
  EXPECT_EQ(dark.At(0.0).maxCoeff(), 0.0f);
}

TEST(Lighting, StepRampSineFollowTheirSchedule) {
  Bench b(Load("baseline", {"perturbations.lighting=[{light: key, kind: ramp, start_s: 1, "
                            "end_s: 3, diffuse: 0.5}, {light: fill, kind: step, start_s: 1, "
                            "end_s: 2, diffuse: 2}, {light: headlight, kind: sine, "
                            "diffuse: 1, amplitude: 0.5, frequency_hz: 1}]"}));
  mjModel* m = b.world->m();
  const int key = mj_name2id(m, mjOBJ_LIGHT, "key"), fill = mj_name2id(m, mjOBJ_LIGHT, "fill");
  const float key0 = m->light_diffuse[3 * key], fill0 = m->light_diffuse[3 * fill];
  b.engine->ApplyWorld(&b.world->perturbed, 0.5);
  EXPECT_FLOAT_EQ(m->light_diffuse[3 * key], key0);
  EXPECT_FLOAT_EQ(m->light_diffuse[3 * fill], fill0);
  b.engine->ApplyWorld(&b.world->perturbed, 2.0);  // ramp halfway, step over
  EXPECT_NEAR(m->light_diffuse[3 * key], 0.75 * key0, 1e-6);
  EXPECT_FLOAT_EQ(m->light_diffuse[3 * fill], fill0);
  b.engine->ApplyWorld(&b.world->perturbed, 1.5);
  EXPECT_NEAR(m->light_diffuse[3 * fill], 2 * fill0, 1e-6);
  b.engine->ApplyWorld(&b.world->perturbed, 10.0);  // ramp held at its end
  EXPECT_NEAR(m->light_diffuse[3 * key], 0.5 * key0, 1e-6);
  b.engine->ApplyTeach(&b.world->perturbed);  // teach: the model's own values
  EXPECT_FLOAT_EQ(m->light_diffuse[3 * key], key0);
}

TEST(Lighting, UnknownLightIsAnInputError) {
  const Scenario s = Load("baseline", {"perturbations.lighting=[{light: sun, diffuse: 2}]"});
  auto w = CreateServoWorld(s);
  EXPECT_THROW(MakePerturbationEngine(s.perturbations, PerturbationContextOf(s), &w->perturbed), InputError);
}

TEST(StaticOcclusion, PaintedInTheRunNotInTheDesiredImage) {
  // The left half of the texture black: the left half of the target goes dark in the run image.
  Bench b(Load("baseline", {"perturbations.static_occlusion={rect_uv: [0, 0, 0.5, 1], gray: 0}"}));
  const GrayImage teach = b.Teach();
  const GrayImage run = b.At(0.0);
  const int w = teach.cols(), h = teach.rows();
  const double left_teach = teach.block(0, 0, h, w / 2).sum();
  EXPECT_LT(run.block(0, 0, h, w / 2 - 2).sum(), 0.001 * left_teach);
  EXPECT_NEAR(run.block(0, w / 2 + 2, h, w / 2 - 2).sum(),
              teach.block(0, w / 2 + 2, h, w / 2 - 2).sum(), 1e-6);
  EXPECT_EQ((b.Teach() - teach).abs().maxCoeff(), 0.0f);  // restored for the desired image
}

TEST(Occluders, MoveAlongTheirPathAndHideAtTeach) {
  Bench b(Load("occluder_pass"));
  const GrayImage teach = b.Teach();
  EXPECT_EQ((b.At(0.0) - teach).abs().maxCoeff(), 0.0f);  // at the path's start: out of view
  const GrayImage mid = b.At(1.5);                         // over the optical axis
  const int cx = mid.cols() / 2, cy = mid.rows() / 2;
  EXPECT_LT(mid(cy, cx), 30.0f);  // dark box (rgba 0.1, lit)
  EXPECT_GT((mid - teach).abs().sum(), 1000.0f);
  EXPECT_EQ((b.At(5.0) - teach).abs().maxCoeff(), 0.0f);  // held at the path's end: gone
  std::vector<OccluderWaypoint> path = {{1.0, Eigen::Vector3d(0, 0, 0)},
                                        {3.0, Eigen::Vector3d(2, 0, 0)}};
  Scenario s = Load("baseline", {"perturbations.occluders=[{path: [{t_s: 0, position_m: [0,0,0]}, "
                                 "{t_s: 1, position_m: [0,0,0]}, {t_s: 2, position_m: [0,0,0]}, "
                                 "{t_s: 3, position_m: [0,0,0]}, {t_s: 4, position_m: [0,0,0]}]}"
                                 ", {path: [{t_s: 0, position_m: [0,0,0]}]}"
                                 ", {path: [{t_s: 0, position_m: [0,0,0]}]}"
                                 ", {path: [{t_s: 0, position_m: [0,0,0]}]}"
                                 ", {path: [{t_s: 0, position_m: [0,0,0]}]}]"});
  auto w = CreateServoWorld(s);
  EXPECT_THROW(MakePerturbationEngine(s.perturbations, PerturbationContextOf(s), &w->perturbed), InputError);  // 5 occluders, 4 slots
}

TEST(Sensor, NoiseIsSeededAndZeroMean) {
  GrayImage flat = GrayImage::Constant(120, 160, 100.0f);
  auto make = [](int seed) {
    Scenario s = Load("noise_5", {"perturbations.sensor.seed=" + std::to_string(seed)});
    auto w = CreateServoWorld(s);
    return MakePerturbationEngine(s.perturbations, PerturbationContextOf(s), &w->perturbed);
  };
  auto a = make(3), b = make(3), c = make(4);
  const GrayImage ia = a->ProcessImage(flat, 0), ib = b->ProcessImage(flat, 0);
  const GrayImage ic = c->ProcessImage(flat, 0);
  EXPECT_EQ((ia - ib).abs().maxCoeff(), 0.0f);  // bit-identical for one seed
  EXPECT_GT((ia - ic).abs().maxCoeff(), 0.0f);
  EXPECT_NEAR(ia.mean(), 100.0, 0.1);
  EXPECT_NEAR(std::sqrt((ia - 100.0f).square().mean()), 5.0, 0.1);
  EXPECT_GT((a->ProcessImage(flat, 1) - ia).abs().maxCoeff(), 0.0f);  // fresh noise per frame
}

TEST(Sensor, BlurVignettingQuantisationLatency) {
  auto engine = [](const std::string& sets) {
    Scenario s = Load("baseline", {"perturbations.sensor=" + sets});
    auto w = CreateServoWorld(s);
    return MakePerturbationEngine(s.perturbations, PerturbationContextOf(s), &w->perturbed);
  };
  GrayImage img = GrayImage::Zero(60, 80);
  img(30, 40) = 255;
  const GrayImage blurred = engine("{blur_sigma_px: 2}")->ProcessImage(img, 0);
  EXPECT_NEAR(blurred.sum(), 255.0, 0.01);                    // energy kept
  EXPECT_NEAR(blurred(30, 40) / blurred(30, 42), std::exp(0.5), 1e-3);  // exp(-d^2 / 2 sigma^2)
  const GrayImage v = engine("{vignetting: 0.4}")->ProcessImage(GrayImage::Constant(61, 81, 100), 0);
  EXPECT_NEAR(v(30, 40), 100.0, 1e-3);
  EXPECT_NEAR(v(0, 0), 60.0, 1e-3);
  EXPECT_NEAR(v(60, 80), 60.0, 1e-3);
  const GrayImage q = engine("{quantize: true}")->ProcessImage(GrayImage::Constant(2, 2, 7.6f), 0);
  EXPECT_EQ(q(0, 0), 8.0f);
  auto late = engine("{latency_frames: 2}");
  for (int i = 0; i < 6; ++i) {
    const GrayImage out = late->ProcessImage(GrayImage::Constant(2, 2, float(i)), i);
    EXPECT_EQ(out(0, 0), float(std::max(0, i - 2)));
  }
}

TEST(Calibration, IntrinsicsZstarHandEyeAndCommandRate) {
  Scenario s = Load("baseline", {"perturbations.calibration={fx_scale: 1.1, fy_scale: 0.9, "
                                 "cx_offset_px: 3, cy_offset_px: -2, zstar_scale: 1.2, "
                                 "hand_eye_rotation_deg: [0, 0, 90]}",
                                 "perturbations.robot={control_rate_hz: 10, "
                                 "joint_velocity_saturation: 0.05}"});
  auto w = CreateServoWorld(s);
  auto e = MakePerturbationEngine(s.perturbations, PerturbationContextOf(s), &w->perturbed);
  const Intrinsics k = e->ControllerIntrinsics(w->k);
  EXPECT_DOUBLE_EQ(k.fx, 1.1 * w->k.fx);
  EXPECT_DOUBLE_EQ(k.fy, 0.9 * w->k.fy);
  EXPECT_DOUBLE_EQ(k.cx, w->k.cx + 3);
  EXPECT_DOUBLE_EQ(k.cy, w->k.cy - 2);
  EXPECT_DOUBLE_EQ(e->ControllerZstar(0.8), 0.96);
  Vector6d v;
  v << 1, 0, 0, 0, 2, 0;
  const Vector6d c = e->ControllerTwistToCamera(v);  // Rz(90): x -> y, y -> -x
  EXPECT_NEAR(c(1), 1, 1e-12);
  EXPECT_NEAR(c(3), -2, 1e-12);
  EXPECT_NEAR(c(0), 0, 1e-12);
  EXPECT_EQ(CommandHoldFrames(s.perturbations, s.camera.rate_hz), 3);
  Vector6d held[6];
  for (int i = 0; i < 6; ++i) held[i] = e->HoldCommand(Vector6d::Constant(i), i);
  EXPECT_EQ(held[2](0), 0);
  EXPECT_EQ(held[3](0), 3);
  EXPECT_EQ(held[5](0), 3);
  for (int a = 0; a < w->m()->nu; ++a) EXPECT_LE(w->m()->actuator_ctrlrange[2 * a + 1], 0.05);
}

// ---- servo runs ----

TEST(Robustness, LightingGainMovesTheCameraAlongTheAxisBySqrtK) {
  const double zstar = 0.8;
  const std::vector<std::string> sets = {"servo.max_iterations=900"};
  const Outcome ref = RunScenario(Load("light_gain_1.00", sets));
  ASSERT_TRUE(Arrived(ref.status)) << ref.status;
  for (const char* name : {"light_gain_0.80", "light_gain_1.30"}) {
    const double k = std::string(name) == "light_gain_0.80" ? 0.8 : 1.3;
    const Outcome o = RunScenario(Load(name, sets));
    EXPECT_TRUE(Arrived(o.status)) << name << ": " << o.status;
    // The camera's position in the desired camera frame: z < 0 is farther from the target.
    const double depth = zstar - o.t_mm(2) / 1000.0;
    std::printf("  k = %.2f: final depth %.4f m, sqrt(k) Z* = %.4f m\n", k, depth,
                std::sqrt(k) * zstar);
    EXPECT_NEAR(depth / (std::sqrt(k) * zstar), 1.0, 0.02) << name;
    // Lateral offset and rotation as without the gain, up to what the changed sampling of the
    // texture at the other depth does to the invariants (measured: <= 1.4 mm, 0.11 deg).
    EXPECT_LT(o.t_mm.head<2>().norm(), ref.t_mm.head<2>().norm() + 2.0) << name;
    EXPECT_LT(o.r_deg.norm(), ref.r_deg.norm() + 0.15) << name;
  }
}

TEST(Robustness, OccludersThatLeaveChangeNothing) {
  const std::vector<std::string> sets = {"servo.max_iterations=900"};
  const Outcome ref = RunScenario(Load("baseline", sets));
  const Outcome o = RunScenario(Load("occluder_pass", sets));
  EXPECT_TRUE(Arrived(ref.status)) << ref.status;
  EXPECT_TRUE(Arrived(o.status)) << o.status;
  EXPECT_LT((o.t_mm - ref.t_mm).norm(), 0.5);
}

using test::PoseTrace;
using test::ReadPoseTrace;

double Rms(const std::vector<double>& x, size_t from) {
  double s = 0;
  for (size_t i = from; i < x.size(); ++i) s += x[i] * x[i];
  return std::sqrt(s / static_cast<double>(x.size() - from));
}

// Noise of sigma = 5 gray levels, 320 x 240, lambda = 1. The plain moments law does not settle:
// the black background's noise enters every moment weighted by x^p y^q and dominates sx, sy and
// alpha (about 20 mm of error). With the dark-background mask (servo.moments.black_level = 8,
// core/dark_background.h) the camera converges and stays within 2 mm for the whole second half of
// the run. It never reaches the 1e-6 feature tolerance (noise): with the default stop rules it
// ends settled; to see the whole second half, the settle and no-progress rules are off here.
TEST(Robustness, NoiseSigma5ConvergesWithin2mmWithBlackLevel) {
  const std::vector<std::string> no_early_stop = {"servo.stop.settle_frames=0",
                                                  "servo.stop.no_progress_frames=0"};
  const Outcome masked = RunScenario(Load("noise_5_black_level", no_early_stop));
  const Outcome plain = RunScenario(Load("noise_5", no_early_stop));
  EXPECT_TRUE(Arrived(masked.status)) << masked.status;
  const PoseTrace m = ReadPoseTrace(masked.dir), p = ReadPoseTrace(plain.dir);
  ASSERT_GE(m.t_mm.size(), 900u);
  ASSERT_GE(p.t_mm.size(), 900u);
  const size_t half = m.t_mm.size() / 2, last300 = m.t_mm.size() - 300;
  const double max_t = *std::max_element(m.t_mm.begin() + half, m.t_mm.end());
  const double max_r = *std::max_element(m.r_deg.begin() + half, m.r_deg.end());
  const double rms_m = Rms(m.t_mm, last300), rms_p = Rms(p.t_mm, p.t_mm.size() - 300);
  std::printf("  noise 5, black level 8: final %.2f mm; second half max %.2f mm, %.3f deg; "
              "RMS of the last 300 frames %.2f mm (without the mask %.2f mm)\n",
              masked.t_mm.norm(), max_t, max_r, rms_m, rms_p);
  EXPECT_LT(masked.t_mm.norm(), 2.0);
  EXPECT_LT(max_t, 2.0);
  EXPECT_LT(max_r, 0.15);
  // The mask is what makes the difference.
  EXPECT_GT(rms_p, 4 * rms_m);
  // With the default rules the masked run stops once it has arrived.
  const Outcome settled = RunScenario(Load("noise_5_black_level"));
  EXPECT_EQ(settled.status, "settled");
  EXPECT_LT(settled.t_mm.norm(), 2.0);
}

}  // namespace
}  // namespace pmvs
