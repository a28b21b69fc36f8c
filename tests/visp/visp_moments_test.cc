// pmvs moments and moment features against ViSP 3.5 (Debian libvisp-dev) on identical 8-bit images.
//
// Images: the synthetic SmoothTexture and the shipped textures/natural.png, warped by WarpPlane
// (supersampled, no MuJoCo), rounded to uint8, and handed byte for byte to both libraries.
//
// Normalisations, mapped explicitly:
//  - ViSP's photometric vpMomentObject::fromImage(I, cam, BLACK, normalize_with_pix_size = true)
//    sums x^p y^q (I / 255) over the pixels (the division by 255 is flg_normalize_intensity, whose
//    default is true, set explicitly below) and multiplies by 1 / (px py). pmvs's defaults are the
//    same: MomentOptions::intensity_scale = 1/255, pixel_area = true (1 / (fx fy)).
//  - ViSP's pixel -> metre conversion is x = (u - u0) / px, y = (v - v0) / py, pixel centres at
//    integer (u, v) (vpPixelMeterConversion::convertPoint, checked below): pmvs's Intrinsics with
//    fx = px, fy = py, cx = u0, cy = v0.
//  - ViSP's object is vpMomentObject(6) (its documentation: order 6 for servoing, the CInvariant
//    interaction matrices need it); pmvs's features need order 4 (kFeatureMomentOrder).
//  - vpMomentCommon(a*, mu3*, alpha*, Z*) takes the reference surface a* = m00 of the desired image,
//    which is pmvs's area_star; Z* is the same.
//
// Where ViSP differs on purpose or by a defect, the test says so and checks the difference itself:
//  (a) ViSP's closed-form xn row (vpFeatureMomentGravityCenterNormalized) has vx entry
//      -an C - A xn - B yn; the chain rule on xn = xg an gives -an C - A xn / 2 - B yn. At A = B = 0
//      they coincide and are compared strictly. At tilted poses that one entry is checked to differ
//      by exactly -A xn / 2, and pmvs's value is checked against finite differences of warped
//      images (ViSP's is not; the test prints both errors).
//  Every other entry (yn, an, sx, sy, px, py, alpha, all six columns) agrees at tilted poses too:
//  ViSP's vpFeatureMomentAlpha and vpFeatureMomentCInvariant use A, B, C the same way (they build
//  on vpFeatureMomentCentered / vpFeatureMomentBasic, i.e. on eq. (29)). Measured: <= 1e-12.
//  (b) alpha: ViSP picks alpha or alpha + pi from the third-order moments (vpMomentAlpha with a
//      reference); pmvs returns 0.5 atan2(2 mu11, mu20 - mu02) in (-pi/2, pi/2]. Compared modulo pi.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpImage.h>
#include <visp3/core/vpMeterPixelConversion.h>
#include <visp3/core/vpMomentAlpha.h>
#include <visp3/core/vpMomentAreaNormalized.h>
#include <visp3/core/vpMomentCInvariant.h>
#include <visp3/core/vpMomentCommon.h>
#include <visp3/core/vpMomentGravityCenterNormalized.h>
#include <visp3/core/vpMomentObject.h>
#include <visp3/core/vpPixelMeterConversion.h>
#include <visp3/io/vpImageIo.h>
#include <visp3/visual_features/vpFeatureMomentCommon.h>

#include "core/plane_warp.h"
#include "core/pose.h"
#include "features/feature.h"
#include "moments/moments.h"
#include "test_support.h"

namespace pmvs {
namespace {

// Deliberately unequal focal lengths and an off-centre principal point, so that a swapped or
// shifted convention cannot pass.
const Intrinsics kK{410.0, 395.0, 161.3, 118.7};
const int kW = 320, kH = 240;
const double kTextureWidth = 0.3, kZstar = 0.8;

vpCameraParameters VispCamera() { return vpCameraParameters(kK.fx, kK.fy, kK.cx, kK.cy); }

Eigen::Isometry3d Pose(double rx, double ry, double rz, Eigen::Vector3d t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = RotationXYZ(rx, ry, rz);
  T.translation() = t;
  return T;
}

const GrayImage& Smooth() {
  static const GrayImage tex = test::SmoothTexture(256);
  return tex;
}

// textures/natural.png read by ViSP (RGB -> gray), as a pmvs GrayImage 0..255.
const GrayImage& Natural() {
  static const GrayImage tex = [] {
    vpImage<unsigned char> I;
    vpImageIo::read(I, test::SourcePath("textures/natural.png"));
    GrayImage t(I.getRows(), I.getCols());
    for (unsigned r = 0; r < I.getRows(); ++r)
      for (unsigned c = 0; c < I.getCols(); ++c) t(r, c) = I[r][c];
    return t;
  }();
  return tex;
}

struct Scene {
  const char* name;
  const GrayImage* texture;
  Eigen::Isometry3d c_T_o;
  bool parallel;
};

std::vector<Scene> Scenes() {
  return {
      {"parallel", &Smooth(), Pose(0, 0, 0.3, {0.02, -0.015, kZstar}), true},
      {"tilted_1", &Smooth(), Pose(0.25, -0.18, 0.1, {-0.03, 0.02, 0.75}), false},
      {"tilted_2", &Smooth(), Pose(-0.3, 0.35, -0.6, {0.01, 0.03, 0.9}), false},
      {"natural_parallel", &Natural(), Pose(0, 0, -0.4, {-0.01, 0.01, 0.85}), true},
      {"natural_tilted", &Natural(), Pose(0.2, 0.3, 0.5, {0.015, -0.01, 0.8}), false},
  };
}

// The desired (reference) pose of each texture: parallel, at Z*.
Eigen::Isometry3d DesiredPose() { return Pose(0, 0, 0.1, {0, 0, kZstar}); }

Gray8Image Render8(const GrayImage& tex, const Eigen::Isometry3d& c_T_o) {
  PlaneWarpOptions opt;
  opt.width = kW;
  opt.height = kH;
  opt.supersample = 3;
  const GrayImage f = WarpPlane(tex, kTextureWidth, c_T_o, kK, opt);
  return f.round().max(0.0f).min(255.0f).cast<std::uint8_t>();
}

vpImage<unsigned char> ToVisp(const Gray8Image& g) {
  vpImage<unsigned char> I(static_cast<unsigned>(g.rows()), static_cast<unsigned>(g.cols()));
  for (int r = 0; r < g.rows(); ++r)
    for (int c = 0; c < g.cols(); ++c) I[r][c] = g(r, c);
  return I;
}

vpMomentObject VispObject(const vpImage<unsigned char>& I, unsigned order) {
  vpMomentObject obj(order);
  obj.setType(vpMomentObject::DENSE_FULL_OBJECT);
  obj.flg_normalize_intensity = true;  // I / 255 (ViSP's default, stated)
  obj.fromImage(I, VispCamera(), vpMomentObject::BLACK, /*normalize_with_pix_size=*/true);
  return obj;
}

TEST(VispMoments, CameraConventionMatches) {
  const vpCameraParameters cam = VispCamera();
  for (double u : {0.0, 17.0, 161.3, 250.5, 319.0}) {
    for (double v : {0.0, 42.0, 118.7, 239.0}) {
      double x = 0, y = 0;
      vpPixelMeterConversion::convertPoint(cam, u, v, x, y);
      EXPECT_NEAR(x, kK.x(u), 1e-15) << u << "," << v;
      EXPECT_NEAR(y, kK.y(v), 1e-15) << u << "," << v;
      double uu = 0, vv = 0;
      vpMeterPixelConversion::convertPoint(cam, x, y, uu, vv);
      EXPECT_NEAR(uu, u, 1e-12);
      EXPECT_NEAR(vv, v, 1e-12);
    }
  }
}

class VispMomentsScene : public ::testing::TestWithParam<int> {};

TEST_P(VispMomentsScene, RawMomentsAgree) {
  const Scene sc = Scenes()[GetParam()];
  const Gray8Image img = Render8(*sc.texture, sc.c_T_o);
  ASSERT_GT(img.cast<int>().sum(), 0);
  const int order = 6;
  MomentOptions mo;
  mo.order = order;
  const Moments m = ComputeMoments(img, kK, mo);
  const vpMomentObject obj = VispObject(ToVisp(img), order);
  double worst = 0;
  for (int p = 0; p <= order; ++p) {
    for (int q = 0; p + q <= order; ++q) {
      const double ref = obj.get(p, q);  // ViSP's get(i, j) is m_ij (x^i y^j)
      const double err = std::abs(m(p, q) - ref) / std::abs(ref);
      worst = std::max(worst, err);
      EXPECT_LT(err, 1e-8) << sc.name << " m" << p << q << ": pmvs " << m(p, q) << " ViSP " << ref;
    }
  }
  std::printf("[visp] %-16s raw moments (order <= 6): max relative error %.2e\n", sc.name, worst);
}

struct VispFeatures {
  std::vector<double> s;      // xn yn an sx sy px py alpha
  std::vector<vpMatrix> L;    // 1 x 6 each
};

const std::vector<std::string> kNames = {"xn", "yn", "an", "sx", "sy", "px", "py", "alpha"};

// ViSP's features for image I, with the desired image's object dst as reference.
VispFeatures ComputeVispFeatures(vpMomentObject& dst, vpMomentObject& obj, const Plane& plane) {
  vpMomentCommon mdb(vpMomentCommon::getSurface(dst), vpMomentCommon::getMu3(dst),
                     vpMomentCommon::getAlpha(dst), kZstar);
  vpFeatureMomentCommon fmc(mdb);
  mdb.updateAll(obj);
  fmc.updateAll(plane.A, plane.B, plane.C);
  bool found = false;
  const auto& gn = static_cast<const vpMomentGravityCenterNormalized&>(
      mdb.get("vpMomentGravityCenterNormalized", found));
  const auto& an = static_cast<const vpMomentAreaNormalized&>(mdb.get("vpMomentAreaNormalized", found));
  const auto& ci = static_cast<const vpMomentCInvariant&>(mdb.get("vpMomentCInvariant", found));
  const auto& al = static_cast<const vpMomentAlpha&>(mdb.get("vpMomentAlpha", found));
  VispFeatures f;
  f.s = {gn.get()[0], gn.get()[1], an.get()[0], ci.Sx(), ci.Sy(), ci.get(12), ci.get(13), al.get()};
  auto& g = fmc.getFeatureGravityNormalized();
  auto& c = fmc.getFeatureCInvariant();
  f.L = {g.interaction(vpFeatureMomentGravityCenterNormalized::selectXn()),
         g.interaction(vpFeatureMomentGravityCenterNormalized::selectYn()),
         fmc.getFeatureAn().interaction(1),
         c.interaction(vpFeatureMomentCInvariant::selectSx()),
         c.interaction(vpFeatureMomentCInvariant::selectSy()),
         c.interaction(vpFeatureMomentCInvariant::selectPx()),
         c.interaction(vpFeatureMomentCInvariant::selectPy()),
         fmc.getFeatureAlpha().interaction(1)};
  return f;
}

FeatureVector PmvsFeatures(const Gray8Image& img, const Plane& plane, double area_star) {
  MomentOptions mo;
  mo.order = kFeatureMomentOrder;
  return StackFeatures(kNames, MakeFeatureInput(ComputeMoments(img, kK, mo), plane, kZstar,
                                                area_star));
}

TEST_P(VispMomentsScene, FeaturesAndInteractionMatricesAgree) {
  const Scene sc = Scenes()[GetParam()];
  const Gray8Image dst_img = Render8(*sc.texture, DesiredPose());
  const Gray8Image img = Render8(*sc.texture, sc.c_T_o);
  vpMomentObject dst = VispObject(ToVisp(dst_img), 6);
  vpMomentObject obj = VispObject(ToVisp(img), 6);
  const Plane plane = PlaneFromPose(sc.c_T_o);
  if (sc.parallel) {
    ASSERT_NEAR(plane.A, 0, 1e-15);
    ASSERT_NEAR(plane.B, 0, 1e-15);
  }
  const VispFeatures v = ComputeVispFeatures(dst, obj, plane);
  MomentOptions mo0;
  mo0.order = 0;
  const double area_star = ComputeMoments(dst_img, kK, mo0)(0, 0);
  const FeatureVector p = PmvsFeatures(img, plane, area_star);

  std::printf("[visp] %-16s A=%+.4f B=%+.4f C=%.4f\n", sc.name, plane.A, plane.B, plane.C);
  for (size_t i = 0; i < kNames.size(); ++i) {
    const std::string& n = kNames[i];
    double ds = p.s(i) - v.s[i];
    if (n == "alpha") {
      // (b): ViSP may return alpha + pi (its third-order disambiguation); compare modulo pi.
      const double k = std::round(ds / M_PI);
      if (k != 0) std::printf("[visp] %-16s alpha: ViSP = pmvs + %.0f pi\n", sc.name, -k);
      ds -= k * M_PI;
    }
    const double s_err = std::abs(ds) / std::abs(v.s[i]);
    EXPECT_LT(s_err, 1e-6) << sc.name << " " << n << ": pmvs " << p.s(i) << " ViSP " << v.s[i];
    ASSERT_EQ(v.L[i].getRows(), 1u);
    ASSERT_EQ(v.L[i].getCols(), 6u);
    double row_max = 0;
    for (int k = 0; k < 6; ++k) row_max = std::max(row_max, std::abs(v.L[i][0][k]));
    double l_err = 0;
    for (int k = 0; k < 6; ++k) {
      const double d = p.L(i, k) - v.L[i][0][k];
      if (n == "xn" && k == 0 && !sc.parallel) {
        // (a): ViSP's vx entry of xn is -an C - A xn - B yn, the chain rule's is
        // -an C - A xn / 2 - B yn: they differ by exactly -A xn / 2 (checked here, and pmvs's
        // value is checked against finite differences in XnVxMatchesFiniteDifferences).
        const double expected = -(-plane.A * p.s(0) / 2);  // pmvs - ViSP = +A xn / 2
        std::printf("[visp] %-16s xn vx: pmvs %+.6e ViSP %+.6e diff %+.3e (A xn / 2 = %+.3e, "
                    "%.2f %% of the row max)\n",
                    sc.name, p.L(i, k), v.L[i][0][k], d, expected, 100 * std::abs(d) / row_max);
        EXPECT_LT(std::abs(d - expected) / row_max, 1e-6) << sc.name;
        continue;
      }
      l_err = std::max(l_err, std::abs(d) / row_max);
      EXPECT_LT(std::abs(d) / row_max, 1e-6)
          << sc.name << " L_" << n << " column " << k << ": pmvs " << p.L(i, k) << " ViSP "
          << v.L[i][0][k];
    }
    std::printf("[visp] %-16s %-5s s %+.6e  |ds|/|s| %.1e  max |dL|/row max %.1e\n", sc.name,
                n.c_str(), v.s[i], s_err, l_err);
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, VispMomentsScene, ::testing::Range(0, 5),
                         [](const ::testing::TestParamInfo<int>& i) {
                           return std::string(Scenes()[i.param].name);
                         });

// (a), the one entry where ViSP and pmvs differ at tilted poses: d xn / d vx by central finite
// differences of warped float images (no quantisation, supersampled: no aliasing).
TEST(VispMoments, XnVxMatchesFiniteDifferences) {
  for (int idx : {1, 2, 4}) {
    const Scene sc = Scenes()[idx];
    PlaneWarpOptions opt;
    opt.width = kW;
    opt.height = kH;
    opt.supersample = 3;
    auto xn_of = [&](const Eigen::Isometry3d& T) {
      MomentOptions mo;
      mo.order = kFeatureMomentOrder;
      const Moments m = ComputeMoments(WarpPlane(*sc.texture, kTextureWidth, T, kK, opt), kK, mo);
      return StackFeatures({"xn"}, MakeFeatureInput(m, PlaneFromPose(T), kZstar, 0.02));
    };
    const FeatureVector f = xn_of(sc.c_T_o);
    Vector6d vx = Vector6d::Zero();
    vx(0) = 1;
    const double dt = 1e-3;
    const double fd = (xn_of(MoveCamera(sc.c_T_o, vx, dt)).s(0) -
                       xn_of(MoveCamera(sc.c_T_o, vx, -dt)).s(0)) / (2 * dt);
    const Plane pl = PlaneFromPose(sc.c_T_o);
    const double pmvs_l = f.L(0, 0);
    const double visp_l = pmvs_l - pl.A * f.s(0) / 2;  // ViSP's formula, -an C - A xn - B yn
    const double row_max = f.L.row(0).cwiseAbs().maxCoeff();
    std::printf("[visp] %-16s d xn/d vx: fd %+.6e  pmvs %+.6e (err %.2e of row max)  ViSP formula "
                "%+.6e (err %.2e)\n",
                sc.name, fd, pmvs_l, std::abs(fd - pmvs_l) / row_max, visp_l,
                std::abs(fd - visp_l) / row_max);
    EXPECT_LT(std::abs(fd - pmvs_l) / row_max, 1e-3) << sc.name;
    // And the FD check discriminates: ViSP's entry is further from the finite difference.
    EXPECT_GT(std::abs(fd - visp_l), 5 * std::abs(fd - pmvs_l)) << sc.name;
  }
}

}  // namespace
}  // namespace pmvs
