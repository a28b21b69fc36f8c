// pmvs ComputeLuminance against ViSP 3.5's vpFeatureLuminance on identical 8-bit images.
//
// Mapping, explicitly:
//  - vpFeatureLuminance::init(nbr, nbc, Z) takes one depth Z for every pixel: ViSP 3.5 assumes a
//    fronto-parallel scene. pmvs takes a plane 1/Z = A x + B y + C; the two coincide at
//    A = B = 0, C = 1 / Z, which is what is compared (the plane at a tilted pose has no ViSP
//    counterpart).
//  - ViSP's border `bord` is fixed at 10 pixels by its constructor (no setter in 3.5); the test
//    derives it from the feature's dimension, (nbr - 2 bord)(nbc - 2 bord), and passes the same
//    border to pmvs.
//  - ViSP's s holds the raw 8-bit values (0..255, no /255), and its gradients are
//    px * derivativeFilterX(I), py * derivativeFilterY(I) (the 7-tap filter). pmvs's s and L use
//    the image's own scale, so the float image handed to pmvs holds the same 0..255 values.
//  - Pixel order: row by row inside the border, in both.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpImage.h>
#include <visp3/io/vpImageIo.h>
#include <visp3/visual_features/vpFeatureLuminance.h>

#include "core/plane_warp.h"
#include "core/pose.h"
#include "features/luminance.h"
#include "test_support.h"

namespace pmvs {
namespace {

const Intrinsics kK{410.0, 395.0, 161.3, 118.7};
const int kW = 320, kH = 240;

Eigen::Isometry3d Pose(double rz, Eigen::Vector3d t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = RotationXYZ(0, 0, rz);
  T.translation() = t;
  return T;
}

GrayImage Texture(bool natural) {
  if (!natural) return test::SmoothTexture(256);
  vpImage<unsigned char> I;
  vpImageIo::read(I, test::SourcePath("textures/natural.png"));
  GrayImage t(I.getRows(), I.getCols());
  for (unsigned r = 0; r < I.getRows(); ++r)
    for (unsigned c = 0; c < I.getCols(); ++c) t(r, c) = I[r][c];
  return t;
}

class VispLuminance : public ::testing::TestWithParam<bool> {};

TEST_P(VispLuminance, ValuesAndInteractionMatrixAgree) {
  const bool natural = GetParam();
  const char* name = natural ? "natural" : "smooth";
  const Eigen::Isometry3d c_T_o = Pose(0.2, {0.01, -0.02, 0.7});
  PlaneWarpOptions opt;
  opt.width = kW;
  opt.height = kH;
  // The natural texture covers the whole view at this pose (no black border): the comparison
  // does not need one.
  const GrayImage warped = WarpPlane(Texture(natural), natural ? 0.6 : 0.3, c_T_o, kK, opt);
  const GrayImage img = warped.round().max(0.0f).min(255.0f);  // 8-bit values, as floats
  vpImage<unsigned char> I(kH, kW);
  for (int r = 0; r < kH; ++r)
    for (int c = 0; c < kW; ++c) I[r][c] = static_cast<unsigned char>(img(r, c));

  const Plane plane = PlaneFromPose(c_T_o);
  ASSERT_NEAR(plane.A, 0, 1e-15);
  ASSERT_NEAR(plane.B, 0, 1e-15);
  const double Z = 1.0 / plane.C;

  vpFeatureLuminance lum;
  vpCameraParameters cam(kK.fx, kK.fy, kK.cx, kK.cy);
  lum.init(kH, kW, Z);
  lum.setCameraParameters(cam);
  lum.buildFrom(I);
  EXPECT_DOUBLE_EQ(lum.get_Z(), Z);
  vpMatrix Lv;
  lum.interaction(Lv);
  const vpColVector sv = lum.get_s();

  // ViSP's border, from its dimension: n = (H - 2b)(W - 2b).
  int bord = -1;
  for (int b = 0; 2 * b < kH; ++b) {
    if (static_cast<unsigned>((kH - 2 * b) * (kW - 2 * b)) == sv.size()) bord = b;
  }
  ASSERT_EQ(bord, 10) << "ViSP 3.5's vpFeatureLuminance border was expected to be 10";

  const LuminanceFeature f = ComputeLuminance(img, kK, plane, bord);
  ASSERT_EQ(f.s.size(), static_cast<Eigen::Index>(sv.size()));
  ASSERT_EQ(f.L.rows(), static_cast<Eigen::Index>(Lv.getRows()));
  ASSERT_EQ(Lv.getCols(), 6u);

  double s_err = 0, l_err = 0;
  int nonzero = 0;
  for (Eigen::Index i = 0; i < f.s.size(); ++i) {
    const double ds = std::abs(f.s(i) - sv[i]) / std::max(1.0, std::abs(sv[i]));
    s_err = std::max(s_err, ds);
    double row_max = 0;
    for (int k = 0; k < 6; ++k) row_max = std::max(row_max, std::abs(Lv[i][k]));
    if (row_max == 0) {  // flat neighbourhood: both rows must be exactly zero
      EXPECT_EQ(f.L.row(i).cwiseAbs().maxCoeff(), 0) << name << " pixel " << i;
      continue;
    }
    ++nonzero;
    for (int k = 0; k < 6; ++k) {
      const double e = std::abs(f.L(i, k) - Lv[i][k]) / row_max;
      l_err = std::max(l_err, e);
      if (e >= 1e-9) {
        ADD_FAILURE() << name << " pixel " << i << " column " << k << ": pmvs " << f.L(i, k)
                      << " ViSP " << Lv[i][k];
        return;
      }
    }
  }
  EXPECT_LT(s_err, 1e-9);
  EXPECT_GT(nonzero, f.s.size() / 10) << "too few textured pixels for a meaningful comparison";
  std::printf("[visp] luminance %-8s Z=%.4f border=%d, %ld pixels (%d textured): max |ds|/|s| "
              "%.1e, max |dL|/row max %.1e\n",
              name, Z, bord, static_cast<long>(f.s.size()), nonzero, s_err, l_err);
}

INSTANTIATE_TEST_SUITE_P(Textures, VispLuminance, ::testing::Values(false, true),
                         [](const ::testing::TestParamInfo<bool>& i) {
                           return std::string(i.param ? "natural" : "smooth");
                         });

}  // namespace
}  // namespace pmvs
