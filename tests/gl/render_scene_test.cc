// Rendered images: row 0 at the top, texture not mirrored, background exactly black, metric depth,
// and OSMesa and EGL agree.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iterator>
#include <memory>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "core/error.h"
#include "render/renderer.h"
#include "robot/camera_pose.h"
#include "robot/inverse_kinematics.h"
#include "robot/mujoco_handlers.h"
#include "robot/scene_loader.h"
#include "test_support.h"

namespace pmvs {
namespace {

// A black texture with one bright square in its top-left quadrant (rows 0..N/2, cols 0..N/2).
std::string MarkerTexture() {
  cv::Mat img(256, 256, CV_8UC3, cv::Scalar(0, 0, 0));
  img(cv::Rect(48, 48, 64, 64)).setTo(cv::Scalar(255, 255, 255));
  const std::string path = test::ScratchDir("render_scene") + "/marker.png";
  cv::imwrite(path, img);
  return path;
}

struct Fixture {
  Scene scene;
  Fixture() {
    SceneOptions o;
    o.scene_path = test::SourcePath("models/scene_plane.xml");
    o.texture_path = MarkerTexture();
    o.target_width = 0.4;
    scene = LoadScene(o);
    // Straight down from 0.8 m above the target centre: image x = world x, image y = world -y.
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = MujocoToCvRotation();
    pose.translation() = Eigen::Vector3d(0, 0, 0.8);
    PlaceCamera(scene.model.get(), scene.data.get(), scene.site_id, pose);
  }
};

// A GL error while a texture uploads is a SetupError naming the texture, not a MuJoCo warning and
// a blank target (docs/reliability.md, "Hostile inputs"), both when the renderer is made
// (mjr_makeContext uploads every texture) and when a texture is uploaded again. Provoked with a
// negative height set on the compiled model: the size check lets it through, and glTexImage2D
// refuses it with GL_INVALID_VALUE.
TEST(RenderScene, AGlErrorInATextureUploadIsASetupErrorNamingIt) {
  const ScopedMujocoHandlers handlers;  // as pmvs's main installs them
  Fixture f;
  mjModel* m = f.scene.model.get();
  int tex = -1;
  for (int i = 0; i < m->ntex; ++i) tex = m->tex_type[i] == mjTEXTURE_2D ? i : tex;
  ASSERT_GE(tex, 0);
  const char* name = mj_id2name(m, mjOBJ_TEXTURE, tex);
  const std::string expected = "texture " + (name ? std::string(name) : std::to_string(tex)) + " (";
  const int height = m->tex_height[tex];
  RenderOptions ro;
  ro.width = 160;
  ro.height = 120;
  const auto expect_setup_error = [&](const std::function<void()>& f, const char* what) {
    try {
      f();
      ADD_FAILURE() << what << ": no error";
    } catch (const SetupError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find(expected), std::string::npos) << what << ": " << msg;
      EXPECT_NE(msg.find("GL_INVALID_VALUE (0x501)"), std::string::npos) << what << ": " << msg;
    }
  };
  {
    Renderer r(m, ro);
    m->tex_height[tex] = -1;
    expect_setup_error([&] { r.UploadTexture(tex); }, "UploadTexture");
    m->tex_height[tex] = height;
    EXPECT_NO_THROW(r.UploadTexture(tex));
  }
  m->tex_height[tex] = -1;
  expect_setup_error([&] { Renderer r(m, ro); }, "Renderer");
  m->tex_height[tex] = height;
  EXPECT_NO_THROW(Renderer(m, ro));
}

TEST(RenderScene, TextureUpright_BackgroundBlack_DepthMetric) {
  Fixture f;
  RenderOptions ro;
  ro.width = 160;
  ro.height = 120;
  Renderer r(f.scene.model.get(), ro);
  GrayImage gray, depth;
  r.RenderGrayDepth(f.scene.data.get(), f.scene.camera_id, &gray, &depth);
  // The bright square is in the top-left of the image, nowhere else.
  const int h = gray.rows(), w = gray.cols();
  const double tl = gray.block(0, 0, h / 2, w / 2).sum();
  const double rest = gray.sum() - tl;
  EXPECT_GT(tl, 1000.0);
  EXPECT_LT(rest, 1e-3 * tl) << "texture mirrored or flipped";
  // Outside the 0.4 m target the floor renders exactly 0 (constant-border assumption).
  EXPECT_EQ(gray(0, 0), 0.0f);
  EXPECT_EQ(gray(h - 1, w - 1), 0.0f);
  // Depth at the image centre = height of the camera above the target (0.8 m).
  EXPECT_NEAR(depth(h / 2, w / 2), 0.8, 1e-3);
  // The floor, 3 mm below the target: depth is z along the optical axis, so constant here.
  EXPECT_NEAR(depth(0, 0), 0.803, 1e-3);
  // RenderRgb + RgbToGray is the same image as the fused gray path.
  const GrayImage slow = RgbToGray(r.RenderRgb(f.scene.data.get(), f.scene.camera_id));
  EXPECT_LT((slow - gray).abs().maxCoeff(), 1e-3);
}

// Helper run in a child process by OsmesaAndEglAgree: MuJoCo binds its GL functions once per
// process, so each backend renders in a process of its own.
TEST(RenderScene, DumpImageForBackend) {
  const char* out = std::getenv("PMVS_RENDER_DUMP");
  if (out == nullptr) GTEST_SKIP() << "helper of OsmesaAndEglAgree";
  Fixture f;
  RenderOptions ro;
  ro.width = 160;
  ro.height = 120;
  ro.backend = ResolveGlBackend("");
  Renderer r(f.scene.model.get(), ro);
  std::printf("%s\n", r.gl().description().c_str());
  const GrayImage g = r.RenderGray(f.scene.data.get(), f.scene.camera_id);
  std::ofstream(out, std::ios::binary).write(reinterpret_cast<const char*>(g.data()), g.size() * 4);
}

std::string RunDump(const std::string& backend, const std::string& path, std::string* log) {
  const std::string cmd = "PMVS_GL=" + backend + " PMVS_RENDER_DUMP=" + path +
                          " /proc/" + std::to_string(getpid()) +
                          "/exe --gtest_filter=RenderScene.DumpImageForBackend 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  char buf[512];
  while (pipe && fgets(buf, sizeof(buf), pipe.get())) *log += buf;
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(RenderScene, OsmesaAndEglAgree) {
  const std::string dir = test::ScratchDir("render_backends");
  std::string log_osmesa, log_egl;
  const std::string a = RunDump("osmesa", dir + "/osmesa.raw", &log_osmesa);
  ASSERT_EQ(a.size(), 160u * 120u * 4u) << log_osmesa;
  const std::string b = RunDump("egl", dir + "/egl.raw", &log_egl);
  if (b.empty() && log_egl.find("EGL unavailable") != std::string::npos) {
    GTEST_SKIP() << log_egl;
  }
  ASSERT_EQ(b.size(), a.size()) << log_egl;
  const auto* fa = reinterpret_cast<const float*>(a.data());
  const auto* fb = reinterpret_cast<const float*>(b.data());
  double diff = 0, sum = 0;
  for (size_t i = 0; i < 160u * 120u; ++i) {
    diff += std::abs(fa[i] - fb[i]);
    sum += fb[i];
  }
  std::printf("mean |osmesa - egl| = %.4f gray levels\n", diff / (160 * 120));
  EXPECT_GT(sum, 1000.0);
  EXPECT_LT(diff / (160 * 120), 0.5);
}

TEST(RenderScene, SecondBackendInOneProcessIsRefused) {
  Fixture f;
  RenderOptions ro;
  ro.width = 32;
  ro.height = 24;
  { Renderer r(f.scene.model.get(), ro); }  // binds this process to OSMesa
  ro.backend = GlBackend::kEgl;
  EXPECT_THROW(Renderer(f.scene.model.get(), ro), SetupError);
}

TEST(RenderScene, UnknownBackendIsAnInputError) {
  EXPECT_EQ(ResolveGlBackend("egl"), GlBackend::kEgl);
  EXPECT_EQ(ResolveGlBackend("osmesa"), GlBackend::kOsmesa);
  try {
    ResolveGlBackend("vulkan");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("vulkan"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("osmesa"), std::string::npos);
  }
}

}  // namespace
}  // namespace pmvs
