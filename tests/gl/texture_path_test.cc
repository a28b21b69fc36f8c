// Textures as the scene gets them (robot/scene_loader.cc, render/renderer.cc): a texture path is
// attribute-escaped in the generated MJCF, so a file named to inject attributes, or holding `<`,
// `&` or a newline, renders its own pixels; a texture larger than the GL's GL_MAX_TEXTURE_SIZE
// is exit 2 naming the file, its size and the limit, instead of a blank target.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>

#include "test_support.h"

namespace pmvs {
namespace {

namespace fs = std::filesystem;

// `pmvs render` of the default scenario at 80x60 with `texture` (written as a JSON string, which
// is YAML, so any character reaches the parser as it is). Returns the exit code.
int RenderWith(const std::string& dir, const std::string& texture, const std::string& png,
               std::string* err) {
  const std::string yaml = dir + "/scenario.yaml";
  std::ofstream(yaml) << "texture: " << nlohmann::json(texture).dump() << "\n"
                      << "camera: {width: 80, height: 60}\n";
  const int rc = test::RunPmvs({"render", yaml, "--out", png}, {}, dir + "/out.txt",
                               dir + "/err.txt");
  *err = test::Slurp(dir + "/err.txt");
  return rc;
}

TEST(TexturePath, MarkupInTheFileNameRendersTheFilesOwnPixels) {
  const std::string dir = test::ScratchDir("texture_path");
  const std::string plain = dir + "/plain.png";
  fs::copy_file(test::SourcePath("textures/natural.png"), plain);
  std::string err;
  ASSERT_EQ(RenderWith(dir, plain, dir + "/plain_view.png", &err), 0) << err;
  const std::string want = test::Slurp(dir + "/plain_view.png");
  ASSERT_FALSE(want.empty());
  // Before escaping, the first name made MuJoCo render its built-in checker board instead. (MuJoCo
  // decodes a texture as PNG by its name's ending, so each name ends in ".png".)
  for (const std::string& name : {std::string("t.png\" builtin=\"checker\" rgb1=\"1 1 1\" "
                                             "rgb2=\"0 0 0\" fileback=\"x.png"),
                                 std::string("a<b&c'd>.png"), std::string("line\nbreak.png")}) {
    const std::string path = dir + "/" + name;
    fs::copy_file(plain, path);
    const std::string view = dir + "/view.png";
    fs::remove(view);
    EXPECT_EQ(RenderWith(dir, path, view, &err), 0) << name << ": " << err;
    EXPECT_EQ(test::Slurp(view), want) << name << ": not the file's own pixels";
  }
}

TEST(TextureSize, AboveTheGlLimitIsExitTwoNamingFileSizeAndLimit) {
  const std::string dir = test::ScratchDir("texture_size");
  const std::string wide = dir + "/wide.png";
  // 17000 x 2: above llvmpipe's 16384 (and every GL's minimum of 1024); a small file.
  ASSERT_TRUE(cv::imwrite(wide, cv::Mat(2, 17000, CV_8UC3, cv::Scalar(200, 100, 50))));
  std::string err;
  EXPECT_EQ(RenderWith(dir, wide, dir + "/view.png", &err), 2) << err;
  EXPECT_EQ(err.rfind("pmvs: error: " + wide + ": texture target_tex is 17000x2 pixels, larger "
                      "than this GL's limit of ", 0),
            0u)
      << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_FALSE(fs::exists(dir + "/view.png"));
}

}  // namespace
}  // namespace pmvs
