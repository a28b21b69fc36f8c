// Every registered servo law through the real servo loop (RunServo: teach, frames, stop policy,
// recorder, summary) on the ray-cast plant (robot.model: raycast, plant/raycast_plant.h), so
// without MuJoCo rendering or GL: it converges from a small displacement, and the law-side stop
// statuses come out of the same loop. The target is the shipped natural texture, 0.4 m wide, at
// Z* = 0.8 m turned 10 deg about the optical axis, seen at 160 x 120.
#include <cstdio>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "control/servo_law.h"
#include "core/error.h"
#include "run_support.h"
#include "test_support.h"

namespace pmvs {
namespace {

Scenario Raycast(const std::vector<std::string>& more) {
  std::vector<std::string> sets = {"robot.model=raycast", "texture=textures/natural.png",
                                   "camera.width=160", "camera.height=120",
                                   "servo.moments.alpha=full_turn", "output.frame_every=0"};
  sets.insert(sets.end(), more.begin(), more.end());
  return LoadDefaultScenario(sets);
}

nlohmann::json Summary(const test::RunOutcome& o) {
  return nlohmann::json::parse(test::Slurp(o.dir + "/summary.json"));
}

class LawsRaycast : public ::testing::TestWithParam<std::string> {};

TEST_P(LawsRaycast, ConvergesFromASmallDisplacementThroughTheServoLoop) {
  const test::RunOutcome o =
      test::RunQuiet(Raycast({"servo.law=" + GetParam(), "servo.max_iterations=900",
                              "servo.luminance.gain=30", "initial.translation_m=[0.01,-0.008,0.02]",
                              "initial.rotation_deg=[1.5,-1,3]"}),
                     "raycast_" + GetParam());
  const nlohmann::json s = Summary(o);
  std::printf("[law] %-16s %s (%s) after %d frames: %.3f mm, %.4f deg on %s\n",
              GetParam().c_str(), o.status.c_str(), s["stop_rule"].get<std::string>().c_str(),
              o.iterations, o.t_mm.norm(), o.r_deg.norm(), s["gl"].get<std::string>().c_str());
  EXPECT_TRUE(s["success"].get<bool>()) << o.status << ": " << s["message"];
  EXPECT_LT(o.t_mm.norm(), 1.0);
  EXPECT_LT(o.r_deg.norm(), 0.1);
  EXPECT_EQ(s["robot_model"], "raycast");
  const std::vector<std::string> e = test::CsvColumn(o.dir + "/log.csv", "error_norm");
  ASSERT_GT(e.size(), 2u);
  EXPECT_LT(std::stod(e.back()), 0.05 * std::stod(e.front()));
}

std::vector<std::string> LawNames() {
  std::vector<std::string> names;
  for (const ServoLawInfo& l : ServoLawRegistry()) names.push_back(l.name);
  return names;
}

INSTANTIATE_TEST_SUITE_P(Registry, LawsRaycast, ::testing::ValuesIn(LawNames()),
                         [](const auto& info) { return info.param; });

TEST(LawsRaycastStatus, TargetMostlyOutOfViewIsLostAtTheFirstFrame) {
  const test::RunOutcome o =
      test::RunQuiet(Raycast({"initial.translation_m=[0.6,0,0]", "initial.rotation_deg=[0,0,0]"}),
                     "raycast_lost");
  EXPECT_EQ(o.status, "target_lost");
  EXPECT_EQ(o.iterations, 0);
  EXPECT_EQ(Summary(o)["failure"]["cause_inferred"], "view");
}

TEST(LawsRaycastStatus, TwoFeaturesForSixDofAreSingular) {
  const test::RunOutcome o = test::RunQuiet(
      Raycast({"servo.features=[xn,yn]", "initial.translation_m=[0.01,0,0]",
               "initial.rotation_deg=[0,0,0]"}),
      "raycast_singular");
  EXPECT_EQ(o.status, "singular");
}

// The dof mask reaches the loop: with only vx, vy, vz, wz controlled (experiment B1's mask) from
// a displacement in those, the camera never turns about x or y.
TEST(LawsRaycastStatus, TheDofMaskKeepsTheOtherDofStill) {
  const test::RunOutcome o = test::RunQuiet(
      Raycast({"servo.features=[xn,yn,an,alpha]", "servo.dof=[vx,vy,vz,wz]",
               "servo.max_iterations=900", "initial.translation_m=[0.01,0.01,0.02]",
               "initial.rotation_deg=[0,0,4]"}),
      "raycast_dof");
  EXPECT_TRUE(Summary(o)["success"].get<bool>()) << o.status;
  EXPECT_LT(o.t_mm.norm(), 1.0);
  EXPECT_LT(o.r_deg.norm(), 0.1);
  EXPECT_LT(std::abs(o.r_deg(0)) + std::abs(o.r_deg(1)), 1e-9);
}

// World-side perturbations need the MuJoCo world: each is refused with its key (none is modelled
// on this plant; docs/robot_models.md); sensor ones run.
TEST(LawsRaycastStatus, WorldPerturbationsAreRefusedAndSensorOnesRun) {
  const std::pair<const char*, const char*> world[] = {
      {"perturbations.occluders", "[{shape: sphere, size: [0.02, 0.02, 0.02], path: [{t_s: 0, "
                                  "position_m: [0, 0, 0.4]}]}]"},
      {"perturbations.lighting", "[{light: key, start_s: 0.5, end_s: 1.5, diffuse: 0.6}]"},
      {"perturbations.teach_lighting", "[{light: key, diffuse: 0.75}]"},
      {"perturbations.material", "{specular: 0.5, shininess: 0.3}"},
      {"perturbations.static_occlusion", "[{rect_uv: [0.1, 0.1, 0.3, 0.4], gray: 40}]"},
      {"perturbations.robot.joint_velocity_saturation", "0.05"},
  };
  for (const auto& [key, value] : world) {
    try {
      test::RunQuiet(Raycast({std::string(key) + "=" + value}), "raycast_world");
      ADD_FAILURE() << key << ": no error";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
  const test::RunOutcome o = test::RunQuiet(
      Raycast({"perturbations.sensor={noise_sigma: 2, seed: 3}", "servo.moments.black_level=4",
               "servo.max_iterations=600", "initial.translation_m=[0.01,-0.008,0.02]",
               "initial.rotation_deg=[1.5,-1,3]"}),
      "raycast_noise");
  EXPECT_LT(o.t_mm.norm(), 3.0) << o.status;
}

}  // namespace
}  // namespace pmvs
