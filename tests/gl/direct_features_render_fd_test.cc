// The direct laws' interaction matrices against finite differences of rendered images: the
// default scene with the tests' smooth texture (test::SmoothTexture, written as a PNG) rendered by
// MuJoCo at 640 x 480, the free camera placed at a tilted pose P and moved by +-v dt, +-2 v dt for
// each of the 6 DOF (the fourth-order central difference). The renders are 8-bit: their
// quantisation, not the formula, limits the smallest usable step, hence:
//   - the Gaussian mixture at two spreads, dt = 1 cm (1e-2 rad): within 2e-3 of the column's norm,
//     the criterion of the ray-cast checks (tests/math/direct_features_fd_test.cc);
//   - each family of discrete orthogonal moments at the strategy's first and last default orders,
//     dt = 3 mm (3e-3 rad; their Krawtchouk and Hahn functions are local, a larger step's
//     truncation error shows), the error averaged over 16 poses within 5 mm and 5 mrad of P (the
//     quantisation falls differently at each), the family's parameters placed from the image at
//     P: within 1e-2. The same harness on ray-cast images stays below 2.1e-4; on renders the vz
//     and wz columns reach 4.3e-3, the size that a 0.1-pixel offset of the projection centre gives
//     on ray-cast images (5.1e-3 in wz, 2.2e-3 in vz), and the renderer's centre is known to
//     0.11 px (docs/testbed.md). docs/direct_laws.md, "Tests".
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>
#include <random>
#include <vector>

#include "core/plane_warp.h"
#include "core/pose.h"
#include "features/gaussian_mixture.h"
#include "features/orthogonal_moments.h"
#include "io/image_io.h"
#include "plant/mujoco_plant.h"
#include "scenario/scenario.h"
#include "test_support.h"

namespace pmvs {
namespace {


class Rendered {
 public:
  Rendered() {
    const GrayImage tex = test::SmoothTexture(512);
    RgbImage rgb;
    rgb.width = static_cast<int>(tex.cols());
    rgb.height = static_cast<int>(tex.rows());
    rgb.data.resize(3 * rgb.width * rgb.height);
    for (int v = 0; v < rgb.height; ++v)
      for (int u = 0; u < rgb.width; ++u)
        for (int c = 0; c < 3; ++c) rgb.pixel(u, v)[c] = static_cast<std::uint8_t>(tex(v, u) + 0.5f);
    const std::string png = test::ScratchDir("direct_render_fd") + "/smooth.png";
    WritePng(png, rgb);
    const Scenario s = ParseScenario(DefaultScenarioText(), "render_fd.yaml",
                                     {"texture=" + png, "camera.width=640", "camera.height=480",
                                      "robot.model=free_camera"});
    world_ = CreateServoWorld(s);
  }
  const Intrinsics& k() const { return world_->k; }
  // The image with the target at c_T_t in the camera frame.
  GrayImage Render(const Eigen::Isometry3d& c_T_t) {
    world_->PlaceCamera(world_->world_T_target * c_T_t.inverse());
    return world_->RenderGray();
  }

 private:
  std::unique_ptr<ServoWorld> world_;
};

Rendered& World() {
  static Rendered r;
  return r;
}

// A tilted view of the target, well inside the image.
Eigen::Isometry3d Pose() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = RotationXYZ(0.2, -0.15, 0.25);
  T.translation() << 0.02, -0.015, 0.85;
  return T;
}

// The base poses: Pose() and, for the moments, 15 more within 5 mm and 5 mrad of it, so that the
// renders' 8-bit quantisation falls differently on the pixels at each (below).
std::vector<Eigen::Isometry3d> BasePoses(int n) {
  std::vector<Eigen::Isometry3d> poses = {Pose()};
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-5e-3, 5e-3);
  while (static_cast<int>(poses.size()) < n) {
    Vector6d v;
    for (int i = 0; i < 6; ++i) v(i) = U(rng);
    poses.push_back(MoveCamera(Pose(), v, 1.0));
  }
  return poses;
}

// Worst over the six DOF of |mean over the base poses P of (fd(P) - L(P) v)| / |L(Pose()) v|, fd
// the fourth-order central difference (truncation O(dt^4), so that dt can be large enough for
// the quantisation to average out), L(P) from interaction(P), value(pose) the features.
template <class I, class F>
double WorstColumnError(int n_poses, double dt, I interaction, F value) {
  const std::vector<Eigen::Isometry3d> poses = BasePoses(n_poses);
  Eigen::MatrixXd mean_err, L0;
  for (const Eigen::Isometry3d& P : poses) {
    const Eigen::MatrixXd L = interaction(P);
    if (L0.size() == 0) L0 = L, mean_err = Eigen::MatrixXd::Zero(L.rows(), 6);
    for (int k = 0; k < 6; ++k) {
      Vector6d v = Vector6d::Zero();
      v(k) = 1;
      auto d = [&](double t) -> Eigen::VectorXd {
        return value(MoveCamera(P, v, t)) - value(MoveCamera(P, v, -t));
      };
      mean_err.col(k) += ((8 * d(dt) - d(2 * dt)) / (12 * dt) - L.col(k)) / poses.size();
    }
  }
  double worst = 0;
  for (int k = 0; k < 6; ++k) {
    const double e = mean_err.col(k).cwiseAbs().maxCoeff() / L0.col(k).norm();
    std::printf("%s%.1e", k ? " " : "[fd]   per column (vx..wz): ", e);
    worst = std::max(worst, e);
  }
  std::printf("\n");
  return worst;
}

TEST(DirectFeaturesRenderFd, GaussianMixture) {
  Rendered& w = World();
  for (double lambda : {3.3, 7.7}) {
    const MixtureGrid grid = MakeMixtureGrid(640, 480, 10, MixtureGridStep(lambda));
    MixtureWorkspace ws;
    const double err = WorstColumnError(
        1, 1e-2,
        [&](const Eigen::Isometry3d& P) {
          return ComputeMixtureJet(w.Render(P), w.k(), PlaneFromPose(P), lambda, grid).L;
        },
        [&](const Eigen::Isometry3d& P) {
          Eigen::VectorXd G;
          MixtureValues(w.Render(P), lambda, grid, ws, G);
          return G;
        });
    std::printf("[fd] rendered pgm lambda %.1f px: %.2e\n", lambda, err);
    EXPECT_LT(err, 2e-3) << lambda;
  }
}

TEST(DirectFeaturesRenderFd, OrthogonalMomentsOfEachFamily) {
  Rendered& w = World();
  const DomGrid grid = MakeDomGrid(640, 480, 10);
  const GrayImage I = w.Render(Pose());
  for (DomFamily f : {DomFamily::kTchebichef, DomFamily::kKrawtchouk, DomFamily::kHahn}) {
    DomAxisParameters qx, qy;  // placed from the image at Pose(), held at every pose
    const DomImageStats st = ComputeDomImageStats(I, grid);
    PlaceDomParameters(f, st, st, grid, qx, qy);
    for (int order : {4, 8}) {
      const DomBasis basis = MakeDomBasis(f, grid, order + 2, qx, qy);
      const double err = WorstColumnError(
          16, 3e-3,
          [&](const Eigen::Isometry3d& P) {
            return DomInteraction(ProjectDom(w.Render(P), w.k(), basis, true), basis, w.k(),
                                  PlaneFromPose(P), order);
          },
          [&](const Eigen::Isometry3d& P) {
            return DomMoments(ProjectDom(w.Render(P), w.k(), basis, false), order);
          });
      std::printf("[fd] rendered dom %-10s order %d: %.2e\n", DomFamilyName(f), order, err);
      EXPECT_LT(err, 1e-2) << DomFamilyName(f) << " order " << order;
    }
  }
}

}  // namespace
}  // namespace pmvs
