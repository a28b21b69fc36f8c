// The ray-cast plant's images against MuJoCo's render of the same view (docs/robot_models.md, "The
// ray-cast renderer"): five poses from near to far and grazing, at the campaigns' 320x240. MuJoCo
// lights the texture (one gain on the flat target) and the ray-cast plant shows it as it is, so the
// gray levels are compared after the one gain that best maps one onto the other (least squares),
// and raw through the correlation. The ray-cast plant samples the texture as MuJoCo does (one
// trilinear sample per pixel at GL's level of detail); the reference warp (camera.raster:
// reference, bilinear on level 0 alone) aliases where the plane is minified.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "plant/servo_plant.h"
#include "scenario/scenario.h"
#include "scenario/scenario_poses.h"

namespace pmvs {
namespace {

struct Agreement {
  double correlation, mad, gain, mad_gain;  // mad_gain: after the best gain g (min |g a - b|^2)
};

Agreement Compare(const GrayImage& mujoco, const GrayImage& raycast) {
  const Eigen::ArrayXd a = Eigen::Map<const Eigen::ArrayXf>(raycast.data(), raycast.size()).cast<double>();
  const Eigen::ArrayXd b = Eigen::Map<const Eigen::ArrayXf>(mujoco.data(), mujoco.size()).cast<double>();
  const double corr = ((a - a.mean()) * (b - b.mean())).sum() /
                      std::sqrt((a - a.mean()).square().sum() * (b - b.mean()).square().sum());
  const double g = (a * b).sum() / (a * a).sum();
  return {corr, (a - b).abs().mean(), g, (g * a - b).abs().mean()};
}

struct View {
  const char* name;
  const char* translation;  // initial.translation_m, the displacement from the desired pose
  const char* rotation;     // initial.rotation_deg
};

TEST(RaycastAgreement, TheRaycastPlantRendersWhatMujocoRendersAtFivePoses) {
  const View views[] = {
      {"desired", "[0,0,0]", "[0,0,0]"},
      {"near", "[0.01,-0.02,-0.35]", "[4,-3,15]"},
      {"tilted", "[0.03,-0.02,0.1]", "[8,-6,20]"},
      {"far", "[0.02,0.01,1.0]", "[3,5,-30]"},
      {"grazing", "[0,-0.2,0.1]", "[-55,0,5]"},
  };
  for (const View& view : views) {
    GrayImage image[3];  // MuJoCo (free camera), ray-cast simd, ray-cast reference
    for (int i = 0; i < 3; ++i) {
      std::vector<std::string> s = {"camera.width=320", "camera.height=240",
                                    "texture=textures/natural.png",
                                    std::string("initial.translation_m=") + view.translation,
                                    std::string("initial.rotation_deg=") + view.rotation};
      s.push_back(i == 0 ? "robot.model=free_camera" : "robot.model=raycast");
      if (i == 2) s.push_back("camera.raster=reference");
      const Scenario sc = LoadDefaultScenario(s);
      std::unique_ptr<ServoPlant> p = MakeServoPlant(sc);
      p->PlaceCamera(p->world_T_target() * InitialTargetPose(sc).inverse());
      image[i] = p->RenderGray();
    }
    const Agreement fast = Compare(image[0], image[1]), ref = Compare(image[0], image[2]);
    std::printf("[raycast] %-8s vs MuJoCo: correlation %.6f (reference warp %.6f), mean |diff| "
                "%.2f gray, %.2f after the gain %.4f (reference %.2f)\n",
                view.name, fast.correlation, ref.correlation, fast.mad, fast.mad_gain, fast.gain,
                ref.mad_gain);
    EXPECT_GT(image[0].sum(), 0) << view.name;
    EXPECT_GT(fast.correlation, 0.9999) << view.name;
    EXPECT_LT(fast.mad_gain, 0.3) << view.name;
    // MuJoCo's directional lights shade the flat target by one gain, whatever the view.
    EXPECT_NEAR(fast.gain, 0.888, 0.01) << view.name;
    // The mipmaps bring every view closer to MuJoCo's than the reference warp (level 0 alone).
    EXPECT_GE(fast.correlation, ref.correlation) << view.name;
    EXPECT_LE(fast.mad_gain, ref.mad_gain) << view.name;
  }
}

}  // namespace
}  // namespace pmvs
