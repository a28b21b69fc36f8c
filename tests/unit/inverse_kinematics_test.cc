// PlaceCamera reaches poses to 1e-6 m, checked on the MuJoCo camera itself (cam_xpos/cam_xmat,
// computed by mj_forward independently of the site that the solver uses).
#include "robot/inverse_kinematics.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/pose.h"
#include "robot/camera_pose.h"
#include "robot/scene_loader.h"
#include "test_support.h"

namespace pmvs {
namespace {

// A camera looking at the world point `look_at` from distance `z`, turned by ViSP angles from
// the straight-down orientation (CV x = world x, z = world -z).
Eigen::Isometry3d Pose(double z, double rx, double ry, double rz, Eigen::Vector3d look_at) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = MujocoToCvRotation() * RotationXYZ(rx, ry, rz);
  T.translation() = look_at - T.linear() * Eigen::Vector3d(0, 0, z);
  return T;
}

class InverseKinematics : public ::testing::Test {
 protected:
  ModelPtr model = LoadModel(test::SourcePath("models/gantry.xml"));
  DataPtr data{mj_makeData(model.get())};
  int site = mj_name2id(model.get(), mjOBJ_SITE, "optical_center");
  int cam = mj_name2id(model.get(), mjOBJ_CAMERA, "camera");
};

TEST_F(InverseKinematics, ReachesPosesToMicrometres) {
  const double deg = M_PI / 180;
  const Eigen::Isometry3d targets[] = {
      Pose(0.8, 0, 0, 10 * deg, {0, 0, 0}),
      Pose(0.3, 0, 0, 0, {0.1, -0.1, 0}),
      Pose(1.9, 5 * deg, -5 * deg, 0, {0, 0, 0}),
      Pose(0.8, 20 * deg, 20 * deg, 30 * deg, {0.1, 0.1, 0}),
      Pose(0.9, 45 * deg, 0, 0, {0.3, 0, 0}),
      Pose(0.9, -30 * deg, 35 * deg, -60 * deg, {-0.2, 0.3, 0}),
  };
  for (const auto& target : targets) {
    const IkResult res = PlaceCamera(model.get(), data.get(), site, target);
    const Eigen::Isometry3d reached = CameraPoseFromCamera(data.get(), cam);
    EXPECT_LT((reached.translation() - target.translation()).norm(), 1e-6);
    EXPECT_LT(ThetaU(reached.linear().transpose() * target.linear()).norm(), 1e-6);
    EXPECT_LT(res.position_error, 1e-6);
    EXPECT_LT(res.iterations, 200);
    for (int i = 0; i < model->nv; ++i) EXPECT_EQ(data->qvel[i], 0.0);
  }
}

TEST_F(InverseKinematics, UnreachablePoseIsAnInputErrorNamingTheJoint) {
  try {
    PlaceCamera(model.get(), data.get(), site, Pose(3.0, 0, 0, 0, {0, 0, 0}));
    FAIL() << "3 m above the floor is out of reach";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'z'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pmvs
