// The scenario schema: the shipped files load, the built-in default equals the paper file, every
// kind of bad input is an InputError naming the file and the key path, and --set works.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "control/moment_feature_law.h"
#include "core/error.h"
#include "scenario/scenario.h"
#include "test_support.h"

namespace pmvs {
namespace {

// gtest alone (no gmock): a substring check that prints the message on failure.
#define EXPECT_CONTAINS(text, sub)                                         \
  do {                                                                     \
    const std::string text_ = (text);                                      \
    EXPECT_NE(text_.find(sub), std::string::npos) << "message: " << text_; \
  } while (0)

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// The InputError message of parsing `yaml` with `sets`, or "" if it parsed.
std::string ErrorOf(const std::string& yaml, const std::vector<std::string>& sets = {}) {
  try {
    ParseScenario(yaml, "scenarios/x.yaml", sets);
  } catch (const InputError& e) {
    std::string msg = e.what();
    EXPECT_EQ(msg.find('\n'), std::string::npos) << "not one line: " << msg;
    return msg;
  }
  return "";
}

TEST(ScenarioParseTest, DefaultEqualsPaperSimFile) {
  const std::string file = test::SourcePath("scenarios/paper_sim_6dof.yaml");
  EXPECT_EQ(DefaultScenarioText(), ReadText(file));
  EXPECT_EQ(ToJson(LoadDefaultScenario()), ToJson(LoadScenario(file)));
}

TEST(ScenarioParseTest, DefaultIsThePaperSimulation) {
  Scenario s = LoadDefaultScenario();
  EXPECT_EQ(s.name, "paper_sim_6dof");
  EXPECT_EQ(s.source, "<default>");
  EXPECT_TRUE(s.initial.translation_m.isApprox(Eigen::Vector3d(0.10, 0.10, 0.70)));
  EXPECT_TRUE(s.initial.rotation_deg.isApprox(Eigen::Vector3d(20, 20, 30)));
  EXPECT_DOUBLE_EQ(s.desired.rotation_deg, 10);
  EXPECT_DOUBLE_EQ(s.desired.depth_m, 0.8);
  EXPECT_EQ(s.servo.features.size(), 6u);
  EXPECT_EQ(s.servo.dof.size(), 6u);
  EXPECT_EQ(s.camera.width, 640);
  EXPECT_EQ(s.output.dir, "runs/paper_sim_6dof");
  EXPECT_TRUE(std::filesystem::path(s.scene).is_absolute());
  EXPECT_TRUE(std::filesystem::exists(s.texture));
}

TEST(ScenarioParseTest, PaperFilesLoad) {
  Scenario b1 = LoadScenario(test::SourcePath("scenarios/paper_b1_4dof.yaml"));
  EXPECT_EQ(b1.servo.dof, (std::vector<std::string>{"vx", "vy", "vz", "wz"}));
  EXPECT_EQ(b1.servo.features, (std::vector<std::string>{"xn", "yn", "an", "alpha"}));
  EXPECT_DOUBLE_EQ(b1.servo.law_params.Get<MomentParams>().gain, 0.2);
  EXPECT_TRUE(b1.initial.translation_m.isApprox(Eigen::Vector3d(-0.10, 0.08, -0.25)));
  EXPECT_TRUE(b1.initial.rotation_deg.isApprox(Eigen::Vector3d(0, 0, 35)));
  Scenario b2 = LoadScenario(test::SourcePath("scenarios/paper_b2_6dof.yaml"));
  EXPECT_DOUBLE_EQ(b2.servo.law_params.Get<MomentParams>().gain, 0.7);
  EXPECT_TRUE(b2.initial.translation_m.isApprox(Eigen::Vector3d(0.1023, 0.4276, 0.10)));
  EXPECT_TRUE(b2.initial.rotation_deg.isApprox(Eigen::Vector3d(25, 15, 12)));
}

TEST(ScenarioParseTest, EmptyTextGivesDefaults) {
  Scenario s = ParseScenario("", "my_run.yaml");
  EXPECT_EQ(s.name, "my_run");
  EXPECT_DOUBLE_EQ(s.servo.law_params.Get<MomentParams>().gain, 0.5);
  EXPECT_FALSE(s.servo.interaction.has_value());  // each law's own
  EXPECT_EQ(s.camera.height, 480);
  EXPECT_DOUBLE_EQ(s.robot.joint_velocity_limit[3], 1.0);
  EXPECT_TRUE(s.perturbations.lighting.empty());
}

TEST(ScenarioParseTest, NegativeGainMessage) {
  EXPECT_EQ(ErrorOf("servo:\n  moments:\n    gain: -1\n"),
            "scenarios/x.yaml: servo.moments.gain: must be a positive finite number, got -1 "
            "(line 3)");
}

TEST(ScenarioParseTest, ErrorsNameTheKeyPath) {
  EXPECT_CONTAINS(ErrorOf("servo:\n  gainn: 1\n"), "scenarios/x.yaml: servo.gainn: unknown key");
  EXPECT_CONTAINS(ErrorOf("colour: red\n"), ": colour: unknown key");
  EXPECT_CONTAINS(ErrorOf("camera:\n  width: abc\n"),
                  "camera.width: must be an integer in [64, 16384], got abc");
  EXPECT_CONTAINS(ErrorOf("camera:\n  width: 0\n"),
                  "camera.width: must be an integer in [64, 16384], got 0");
  EXPECT_CONTAINS(ErrorOf("camera:\n  height: 2.5\n"), "camera.height:");
  EXPECT_CONTAINS(ErrorOf("camera:\n  fovy_deg: 180\n"), "camera.fovy_deg:");
  EXPECT_CONTAINS(ErrorOf("camera:\n  msaa: 32\n"), "camera.msaa: must be an integer in [0, 16]");
  EXPECT_CONTAINS(ErrorOf("servo:\n  moments: {gain: .nan}\n"),
                  "servo.moments.gain: must be a positive finite number, got .nan");
  EXPECT_CONTAINS(ErrorOf("servo:\n  moments: {gain: .inf}\n"), "servo.moments.gain:");
  EXPECT_CONTAINS(ErrorOf("servo:\n  weighted: {gain: \"0.5\"}\n"), "servo.weighted.gain:");
  EXPECT_CONTAINS(ErrorOf("servo:\n  luminance: {gain: [1]}\n"), "got a sequence");
  EXPECT_CONTAINS(ErrorOf("servo: 3\n"), "servo: must be a map");
  EXPECT_CONTAINS(ErrorOf("servo:\n  features: [xn, zz]\n"), "servo.features[1]: must be one of");
  EXPECT_CONTAINS(ErrorOf("servo:\n  features: [xn, xn]\n"), "servo.features[1]: repeats");
  EXPECT_CONTAINS(ErrorOf("servo:\n  dof: []\n"), "servo.dof:");
  EXPECT_CONTAINS(ErrorOf("servo:\n  interaction: sometimes\n"),
                  "servo.interaction: must be one of");
  EXPECT_CONTAINS(ErrorOf("servo:\n  border:\n    policy: panic\n"), "servo.border.policy:");
  EXPECT_CONTAINS(ErrorOf("servo:\n  adaptive_gain:\n    enabled: maybe\n"),
                  "servo.adaptive_gain.enabled: must be true or false");
  EXPECT_CONTAINS(ErrorOf("initial:\n  translation_m: [0, 0]\n"),
                  "initial.translation_m: must be a sequence of 3 numbers");
  EXPECT_CONTAINS(ErrorOf("initial:\n  rotation_deg: [0, .nan, 0]\n"), "initial.rotation_deg[1]:");
  EXPECT_CONTAINS(ErrorOf("robot:\n  joint_velocity_limit: [1, 1]\n"),
                  "robot.joint_velocity_limit:");
  EXPECT_CONTAINS(ErrorOf("physics:\n  timestep: 0.1\n"), "physics.timestep: must not exceed");
  EXPECT_CONTAINS(ErrorOf("name: \"a/b\"\n"), "name:");
  EXPECT_CONTAINS(ErrorOf("servo:\n  moments:\n    gain: 1\n    gain: 2\n"),
                  "servo.moments.gain: repeated key");
  EXPECT_CONTAINS(ErrorOf("output:\n  frame_every: -1\n"), "output.frame_every:");
}

TEST(ScenarioParseTest, MissingFilesNameTheKey) {
  EXPECT_CONTAINS(ErrorOf("scene: models/nope.xml\n"),
                  "scenarios/x.yaml: scene: file not found: models/nope.xml");
  EXPECT_CONTAINS(ErrorOf("texture: nope.png\n"), "texture: file not found");
  EXPECT_THROW(LoadScenario("/nonexistent/scenario.yaml"), InputError);
}

TEST(ScenarioParseTest, RelativePathsResolveBesideTheScenario) {
  const std::string dir = test::ScratchDir("scenario_paths");
  std::ofstream(dir + "/my_scene.xml") << "<mujoco/>";
  std::ofstream(dir + "/run.yaml") << "scene: my_scene.xml\n";
  Scenario s = LoadScenario(dir + "/run.yaml");
  EXPECT_TRUE(std::filesystem::equivalent(s.scene, dir + "/my_scene.xml"));
  EXPECT_EQ(s.name, "run");
}

TEST(ScenarioParseTest, MalformedYamlGivesLineAndColumn) {
  std::string msg = ErrorOf("servo:\n  moments:\n    gain: [1, 2\n");
  EXPECT_CONTAINS(msg, "scenarios/x.yaml:");
  EXPECT_CONTAINS(msg, "malformed YAML");
  msg = ErrorOf("a: b: c\n");
  EXPECT_CONTAINS(msg, "scenarios/x.yaml:1:");
  EXPECT_CONTAINS(ErrorOf("- 1\n- 2\n"), "must be a YAML map");
}

TEST(ScenarioParseTest, SetOverrides) {
  Scenario s = ParseScenario(
      "servo:\n  moments: {gain: 0.3}\n", "x.yaml",
      {"servo.moments.gain=0.9", "initial.translation_m=[0,0,0.2]",
       "perturbations.sensor.noise_sigma=2", "camera.gl=egl", "servo.dof=[vx, vy]",
       "servo.adaptive_gain={enabled: true}"});
  EXPECT_DOUBLE_EQ(s.servo.law_params.Get<MomentParams>().gain, 0.9);
  EXPECT_TRUE(s.initial.translation_m.isApprox(Eigen::Vector3d(0, 0, 0.2)));
  EXPECT_DOUBLE_EQ(s.perturbations.sensor.noise_sigma, 2);
  EXPECT_EQ(s.camera.gl, "egl");
  EXPECT_EQ(s.servo.dof.size(), 2u);
  EXPECT_TRUE(s.servo.adaptive_gain.enabled);
  EXPECT_EQ(s.sets.size(), 6u);
  // An index reaches into a list.
  Scenario l =
      ParseScenario("perturbations:\n  lighting:\n    - {light: all, start_s: 1, diffuse: 0.5}\n",
                    "x.yaml", {"perturbations.lighting.0.start_s=2.5"});
  EXPECT_DOUBLE_EQ(l.perturbations.lighting[0].start_s, 2.5);
}

TEST(ScenarioParseTest, BadSetsAreErrors) {
  EXPECT_CONTAINS(ErrorOf("", {"servo.gainn=0.5"}),
                  "--set servo.gainn=0.5: servo.gainn: unknown key");
  EXPECT_CONTAINS(ErrorOf("", {"servo.moments.gain=-2"}),
                  "--set servo.moments.gain=-2: servo.moments.gain: must be a positive finite "
                  "number, got -2");
  EXPECT_CONTAINS(ErrorOf("", {"servo.moments.gain"}),
                  "--set servo.moments.gain: expected key.path=value");
  EXPECT_CONTAINS(ErrorOf("", {"servo.moments.gain="}), "--set servo.moments.gain=: needs a value");
  EXPECT_CONTAINS(ErrorOf("", {"servo..moments.gain=1"}), "empty component");
  EXPECT_CONTAINS(ErrorOf("servo:\n  moments: {gain: 1}\n", {"servo.moments.gain.x=1"}),
                  "servo.moments.gain is a single value");
  EXPECT_CONTAINS(ErrorOf("", {"initial.translation_m=[0,0"}), "not valid YAML");
  EXPECT_CONTAINS(ErrorOf("", {"perturbations.lighting.0.start_s=1"}), "perturbations.lighting");
}

TEST(ScenarioParseTest, Perturbations) {
  const char* yaml = R"(
perturbations:
  lighting:
    - {light: headlight, start_s: 1, end_s: 3, kind: ramp, diffuse: [0.7, 0.7, 0.6]}
    - {light: all, start_s: 0, kind: sine, frequency_hz: 0.5, amplitude: 0.2, diffuse: 1}
  teach_lighting:
    - {light: ambient, ambient: 0.5}
  material: {specular: 0.3, shininess: 0.5}
  occluders:
    - shape: sphere
      size: [0.03, 0.03, 0.03]
      rgba: [1, 0, 0, 1]
      path: [{t_s: 0, position_m: [0, 0, 0.3]}, {t_s: 2, position_m: [0.1, 0, 0.3]}]
  static_occlusion: {rect_uv: [0, 0, 0.25, 0.5], gray: 128}
  sensor: {noise_sigma: 1.5, quantize: true, latency_frames: 2, seed: 7}
  calibration: {fx_scale: 1.05, hand_eye_rotation_deg: [1, 0, 0]}
  robot: {joint_velocity_saturation: 0.2}
)";
  const Perturbations p = ParseScenario(yaml, "x.yaml").perturbations;
  ASSERT_EQ(p.lighting.size(), 2u);
  EXPECT_EQ(p.lighting[0].kind, LightingKind::kRamp);
  EXPECT_DOUBLE_EQ(*p.lighting[0].end_s, 3);
  EXPECT_TRUE(p.lighting[1].diffuse->isApprox(Eigen::Vector3d::Ones()));
  ASSERT_EQ(p.teach_lighting.size(), 1u);
  EXPECT_DOUBLE_EQ(*p.material->specular, 0.3);
  EXPECT_FALSE(p.material->reflectance);
  ASSERT_EQ(p.occluders.size(), 1u);
  EXPECT_EQ(p.occluders[0].path.size(), 2u);
  ASSERT_EQ(p.static_occlusion.size(), 1u);
  EXPECT_DOUBLE_EQ(p.static_occlusion[0].gray, 128);
  EXPECT_EQ(p.sensor.latency_frames, 2);
  EXPECT_EQ(p.sensor.seed, 7u);
  EXPECT_DOUBLE_EQ(p.calibration.fx_scale, 1.05);
  EXPECT_DOUBLE_EQ(*p.robot.joint_velocity_saturation, 0.2);
  EXPECT_FALSE(p.robot.control_rate_hz);
}

TEST(ScenarioParseTest, BadPerturbations) {
  EXPECT_CONTAINS(
      ErrorOf(
          "perturbations:\n  lighting:\n    - {light: all, start_s: 2, end_s: 1, diffuse: 1}\n"),
      "perturbations.lighting[0].end_s: must be later than start_s");
  EXPECT_CONTAINS(
      ErrorOf("perturbations:\n  lighting:\n    - {light: all, kind: ramp, diffuse: 1}\n"),
      "perturbations.lighting[0].end_s: a ramp needs end_s");
  EXPECT_CONTAINS(ErrorOf("perturbations:\n  lighting:\n    - {light: all}\n"), "changes nothing");
  EXPECT_CONTAINS(
      ErrorOf("perturbations:\n  teach_lighting:\n    - {light: all, start_s: 1, diffuse: 1}\n"),
      "perturbations.teach_lighting[0].start_s: unknown key");
  EXPECT_CONTAINS(ErrorOf("perturbations:\n  static_occlusion: {rect_uv: [0.5, 0, 0.2, 1]}\n"),
                  "perturbations.static_occlusion.rect_uv: must have u0 < u1");
  EXPECT_CONTAINS(ErrorOf("perturbations:\n  occluders:\n    - {shape: cone, path: [{t_s: 0, "
                          "position_m: [0,0,0]}]}\n"),
                  "perturbations.occluders[0].shape:");
  EXPECT_CONTAINS(ErrorOf("perturbations:\n  occluders:\n    - {shape: box}\n"),
                  "perturbations.occluders[0].path: needs at least one waypoint");
  EXPECT_CONTAINS(ErrorOf("perturbations:\n  sensor: {noise_sigma: -1}\n"),
                  "perturbations.sensor.noise_sigma: must be a non-negative");
  EXPECT_CONTAINS(ErrorOf("perturbations:\n  wind: 3\n"), "perturbations.wind: unknown key");
}

TEST(ScenarioParseTest, YamlRoundTrip) {
  Scenario s =
      LoadScenario(test::SourcePath("scenarios/paper_b2_6dof.yaml"),
                   {"perturbations.sensor.noise_sigma=0.1",
                    "perturbations.lighting=[{light: all, start_s: 1, diffuse: [0.7, 0.8, 0.9]}]",
                    "description=\"with: colons, and \\\"quotes\\\"\"", "servo.luminance.gain=3",
                    "servo.moments.black_level=8"});
  Scenario back = ParseScenario(ToYaml(s), "roundtrip.yaml");
  EXPECT_EQ(ToJson(back), ToJson(s)) << ToYaml(s);
}

// The moment laws' keys moved into servo.moments; the old spellings still read, with a warning
// (scenarios/README.md, "servo").
TEST(ScenarioParseTest, DeprecatedMomentKeysReadIntoTheMomentsBlock) {
  testing::internal::CaptureStderr();
  const Scenario old_keys = ParseScenario(
      "servo: {alpha: half_turn, black_level: 7, intensity_compensation: true}\n", "old.yaml");
  const std::string warnings = testing::internal::GetCapturedStderr();
  const Scenario new_keys = ParseScenario(
      "servo: {moments: {alpha: half_turn, black_level: 7, intensity_compensation: true}}\n",
      "old.yaml");
  EXPECT_EQ(ToJson(old_keys), ToJson(new_keys));
  const MomentParams& p = old_keys.servo.law_params.Get<MomentParams>();
  EXPECT_EQ(p.alpha, AlphaMode::kHalfTurn);
  EXPECT_DOUBLE_EQ(p.black_level, 7);
  EXPECT_TRUE(p.intensity_compensation);
  EXPECT_NE(warnings.find("old.yaml: servo.alpha is deprecated, read as servo.moments.alpha"),
            std::string::npos) << warnings;
  EXPECT_NE(warnings.find("servo.black_level is deprecated"), std::string::npos);
  // The defaults, without the block: full-turn alpha, no mask, no compensation.
  const Scenario defaults = ParseScenario("", "d.yaml");
  const MomentParams& d = defaults.servo.law_params.Get<MomentParams>();
  EXPECT_EQ(d.alpha, AlphaMode::kFullTurn);
  EXPECT_DOUBLE_EQ(d.black_level, 0);
  EXPECT_FALSE(d.intensity_compensation);
}

// servo.gain, the moment laws' gain before each law had its own, still reads for this release as
// servo.moments.gain and servo.weighted.gain, with a warning; the luminance law keeps its own 30.
// Beside either new key it is an error naming both (scenarios/README.md, "servo").
TEST(ScenarioParseTest, DeprecatedGainReadsAsTheMomentLawsGains) {
  testing::internal::CaptureStderr();
  const Scenario old_key = ParseScenario("servo: {gain: 0.3}\n", "old.yaml");
  const Scenario old_set = ParseScenario("", "old.yaml", {"servo.gain=0.3"});
  const std::string warnings = testing::internal::GetCapturedStderr();
  const Scenario new_keys =
      ParseScenario("servo: {moments: {gain: 0.3}, weighted: {gain: 0.3}}\n", "old.yaml");
  EXPECT_EQ(ToJson(old_key), ToJson(new_keys));
  EXPECT_EQ(ToJson(old_set), ToJson(new_keys));
  EXPECT_DOUBLE_EQ(old_key.servo.law_params.Get<MomentParams>().gain, 0.3);
  EXPECT_EQ(ToJson(old_key)["servo"]["weighted"]["gain"], 0.3);
  EXPECT_EQ(ToJson(old_key)["servo"]["luminance"]["gain"], 30);
  EXPECT_FALSE(ToJson(old_key)["servo"].contains("gain"));
  EXPECT_NE(warnings.find("old.yaml: servo.gain is deprecated, read as servo.moments.gain and "
                          "servo.weighted.gain"),
            std::string::npos)
      << warnings;
  // Beside a new key: an error naming both, from the file or from a --set.
  EXPECT_CONTAINS(ErrorOf("servo:\n  gain: 0.3\n  moments: {gain: 0.4}\n"),
                  "scenarios/x.yaml: servo.gain: given with servo.moments.gain; servo.gain is "
                  "deprecated");
  EXPECT_CONTAINS(ErrorOf("servo:\n  weighted: {gain: 0.4}\n", {"servo.gain=0.3"}),
                  "servo.gain: given with servo.weighted.gain");
  // Its value is checked under its own name.
  EXPECT_EQ(ErrorOf("servo:\n  gain: -1\n"),
            "scenarios/x.yaml: servo.gain: must be a positive finite number, got -1 (line 2)");
  EXPECT_CONTAINS(ErrorOf("", {"servo.gain=-2"}),
                  "--set servo.gain=-2: servo.gain: must be a positive finite number, got -2");
}

// Texts a new user may meet: a UTF-8 byte order mark reads as the same scenario; 10^5 levels of
// nested sequences are one InputError, not a crash.
TEST(ScenarioParseTest, ByteOrderMarkAndDeepNesting) {
  const Scenario bom =
      ParseScenario("\xEF\xBB\xBFservo:\n  moments: {gain: 0.7}\n", "scenarios/x.yaml", {});
  EXPECT_DOUBLE_EQ(bom.servo.law_params.Get<MomentParams>().gain, 0.7);
  const std::string deep = std::string(100000, '[') + std::string(100000, ']') + "\n";
  EXPECT_FALSE(ErrorOf(deep).empty());
}

}  // namespace
}  // namespace pmvs
