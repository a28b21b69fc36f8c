// The shipped models compile without warnings, simulate without MuJoCo warnings, hold still under
// gravity compensation, and bad inputs fail with one-line InputErrors naming the file.
#include "robot/scene_loader.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include <gtest/gtest.h>

#include "core/error.h"
#include "robot/actuation.h"
#include "test_support.h"

namespace pmvs {
namespace {

SceneOptions Default() {
  SceneOptions o;
  o.scene_path = test::SourcePath("models/scene_plane.xml");
  return o;
}

TEST(SceneLoader, GantryCompilesAlone) {
  std::string warning;
  ModelPtr m = LoadModel(test::SourcePath("models/gantry.xml"), &warning);
  EXPECT_TRUE(warning.empty()) << warning;
  EXPECT_EQ(m->nv, 6);
  EXPECT_EQ(m->nu, 6);
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_SITE, "optical_center"), 0);
}

TEST(SceneLoader, SceneSimulatesWithoutWarningsAndHoldsStillUnderGravity) {
  Scene s = LoadScene(Default());
  EXPECT_TRUE(s.compile_warning.empty()) << s.compile_warning;
  mjModel* m = s.model.get();
  mjData* d = s.data.get();
  for (const char* light : {"key", "fill"}) EXPECT_GE(mj_name2id(m, mjOBJ_LIGHT, light), 0);
  EXPECT_GE(mj_name2id(m, mjOBJ_CAMERA, "overview"), 0);
  EXPECT_GE(mj_name2id(m, mjOBJ_GEOM, "target"), 0);
  EXPECT_NE(m->opt.gravity[2], 0.0);
  // Tilt the wrist so gravity loads every joint, then hold zero velocity for 0.5 s.
  d->qpos[3] = 0.3;
  d->qpos[4] = -0.4;
  d->qpos[5] = 0.5;
  mj_forward(m, d);
  std::vector<double> q0(d->qpos, d->qpos + m->nq);
  for (int i = 0; i < 500; ++i) StepCompensated(m, d);
  CheckNoWarnings(m, d);
  for (int i = 0; i < m->nq; ++i) EXPECT_NEAR(d->qpos[i], q0[i], 1e-9) << "joint " << i;
}

TEST(SceneLoader, WithoutCompensationTheColumnSags) {
  // Guards the test above: gravity really acts on the gantry.
  Scene s = LoadScene(Default());
  const double z0 = s.data->qpos[2];
  for (int i = 0; i < 200; ++i) mj_step(s.model.get(), s.data.get());
  EXPECT_LT(s.data->qpos[2], z0 - 1e-5);
}

TEST(SceneLoader, TextureAndSizeAreChosenWithoutEditingXml) {
  SceneOptions o = Default();
  o.texture_path = test::SourcePath("textures/natural.png");
  o.target_width = 0.3;
  Scene s = LoadScene(o);
  EXPECT_DOUBLE_EQ(s.target_width, 0.3);
  EXPECT_DOUBLE_EQ(s.target_height, 0.3);
  const int geom = mj_name2id(s.model.get(), mjOBJ_GEOM, "target");
  // Bounding sphere of the 0.3 x 0.3 x 0.002 slab about its centroid.
  EXPECT_NEAR(s.model->geom_rbound[geom], std::sqrt(2 * 0.15 * 0.15 + 0.001 * 0.001), 1e-6);
  EXPECT_EQ(s.model->vis.global.offwidth, 640);
}

void ExpectInputError(const SceneOptions& o, const std::string& needle) {
  try {
    LoadScene(o);
    FAIL() << "no error, wanted one mentioning " << needle;
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(needle), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

TEST(SceneLoader, BadInputsNameTheFile) {
  SceneOptions o = Default();
  o.scene_path = "/nonexistent/scene.xml";
  ExpectInputError(o, "/nonexistent/scene.xml");

  o = Default();
  o.texture_path = "/nonexistent/tex.png";
  ExpectInputError(o, "/nonexistent/tex.png");

  const std::string dir = test::ScratchDir("scene_loader");
  const std::string not_png = dir + "/fake.png";
  std::ofstream(not_png) << "not a png at all, just text";
  o.texture_path = not_png;
  ExpectInputError(o, "fake.png");

  const std::string broken = dir + "/broken.xml";
  std::ofstream(broken) << "<mujoco><asset><mesh name=\"target_mesh\" vertex=\"0 0 0 1 0 0 0 1 0 0 0 1\"/>"
                           "</asset><worldbody><geom type=\"foo\"/></worldbody></mujoco>";
  o = Default();
  o.scene_path = broken;
  ExpectInputError(o, "broken.xml");
  ExpectInputError(o, "foo");  // MuJoCo's own message is included

  const std::string no_camera = dir + "/no_camera.xml";
  std::ofstream(no_camera) << "<mujoco><asset><texture name=\"target_tex\" type=\"2d\" builtin=\"checker\""
                              " width=\"8\" height=\"8\"/><mesh name=\"target_mesh\" vertex=\"0 0 0 1 0 0"
                              " 0 1 0 0 0 1\"/></asset><worldbody/></mujoco>";
  o.scene_path = no_camera;
  ExpectInputError(o, "camera");
}

// mujoco-testxml (libmujoco-samples) compiles, saves, reloads and compares; it exits 0 even on
// errors, so its output is what counts.
TEST(SceneLoader, MujocoTestxmlAcceptsTheModels) {
  const char* tool = "/usr/bin/mujoco-testxml";
  if (!std::filesystem::exists(tool)) GTEST_SKIP() << "mujoco-testxml not installed (libmujoco-samples)";
  for (const char* model : {"models/gantry.xml", "models/scene_plane.xml"}) {
    const std::string cmd = "cd " + test::ScratchDir("testxml") + " && " + tool + " " +
                            test::SourcePath(model) + " 2>&1";
    std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
    ASSERT_TRUE(pipe);
    std::string out;
    char buf[256];
    while (fgets(buf, sizeof(buf), pipe.get())) out += buf;
    EXPECT_NE(out.find("Comparison of original and saved model"), std::string::npos) << out;
    EXPECT_EQ(out.find("rror"), std::string::npos) << out;
    EXPECT_EQ(out.find("arning"), std::string::npos) << out;
    double diff = 1;
    const size_t at = out.find("Max difference :");
    ASSERT_NE(at, std::string::npos) << out;
    diff = std::stod(out.substr(at + 16));
    EXPECT_LT(diff, 1e-5) << out;  // degree -> radian round trip of the joint ranges
  }
}

}  // namespace
}  // namespace pmvs
