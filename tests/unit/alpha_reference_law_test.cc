// Full-turn alpha in the moment laws when the taught image cannot pick a branch
// (docs/alpha_full_turn.md, "A reference without a sign"): a centrally symmetric target has no
// third-order moments, so the law keeps alpha on its half turn for the run, wraps its error
// modulo pi, and says so once (a warning, and law_details.alpha in summary.json). Without that,
// alpha* near 90 deg turned by 20 deg read as -160 deg.
#include <cmath>

#include <gtest/gtest.h>

#include "control/moment_feature_law.h"
#include "control/servo_law.h"
#include "core/plane_warp.h"
#include "core/pose.h"
#include "test_support.h"

namespace pmvs {
namespace {

const Intrinsics kK{144.85, 144.85, 79.5, 59.5};  // 160 x 120, fovy 45 deg
constexpr double kZstar = 0.8, kWidth = 0.4;

// An elliptical Gaussian blob: a half turn maps it onto itself.
GrayImage SymmetricBlob() {
  GrayImage blob(256, 256);
  for (int v = 0; v < 256; ++v) {
    for (int u = 0; u < 256; ++u) {
      const double x = (u + 0.5) / 256 - 0.5, y = (v + 0.5) / 256 - 0.5;
      const double c = std::cos(0.5), s = std::sin(0.5);
      const double a = c * x + s * y, b = -s * x + c * y;
      blob(v, u) = static_cast<float>(220 * std::exp(-0.5 * (a * a / 0.015 + b * b / 0.004)));
    }
  }
  return blob;
}

GrayImage View(const GrayImage& texture, double rz_deg) {
  Eigen::Isometry3d c_T_o = Eigen::Isometry3d::Identity();
  c_T_o.linear() = RotationXYZ(0, 0, rz_deg * M_PI / 180);
  c_T_o.translation() = Eigen::Vector3d(0, 0, kZstar);
  PlaneWarpOptions o;
  o.width = 160;
  o.height = 120;
  o.supersample = 2;
  return WarpPlane(texture, kWidth, c_T_o, kK, o);
}

// e_alpha of the view turned by turn_deg from the taught one at rz0_deg.
double AlphaError(const std::string& alpha, const GrayImage& texture, double rz0_deg,
                  double turn_deg, std::unique_ptr<ServoLaw>* law_out = nullptr) {
  ServoConfig c;
  for (const auto& [name, mode] : AlphaModeNames()) {
    if (name == alpha) c.law_params.Mutable<MomentParams>().alpha = mode;
  }
  std::unique_ptr<ServoLaw> law = MakeServoLaw(c);
  law->Teach(View(texture, rz0_deg), kK, Plane{0, 0, 1 / kZstar});
  const GrayImage now = View(texture, rz0_deg + turn_deg);
  ServoFrame f;
  f.image = &now;
  f.k = kK;
  const ServoCommand cmd = law->Step(f);
  EXPECT_EQ(cmd.e.size(), 6);
  if (law_out) *law_out = std::move(law);
  return cmd.e(5) * 180 / M_PI;  // alpha is the last of (xn, yn, an, sx, sy, alpha)
}

// alpha* of the view taught at rz0_deg.
double TaughtAlphaDeg(const GrayImage& texture, double rz0_deg) {
  ServoConfig c;
  c.law_params.Mutable<MomentParams>().alpha = AlphaMode::kHalfTurn;
  std::unique_ptr<ServoLaw> law = MakeServoLaw(c);
  const GrayImage taught = View(texture, rz0_deg);
  law->Teach(taught, kK, Plane{0, 0, 1 / kZstar});
  ServoFrame f;
  f.image = &taught;
  f.k = kK;
  return law->Step(f).s_star(5) * 180 / M_PI;
}

TEST(AlphaReferenceLaw, ASymmetricTargetKeepsHalfTurnAndSaysSo) {
  const GrayImage blob = SymmetricBlob();
  std::unique_ptr<ServoLaw> law;
  AlphaError("full_turn", blob, 0, 20, &law);
  ASSERT_EQ(law->Warnings().size(), 1u);
  EXPECT_NE(law->Warnings()[0].find("half_turn"), std::string::npos) << law->Warnings()[0];
  EXPECT_EQ(law->Summary()["alpha"]["mode"], "full_turn");
  EXPECT_EQ(law->Summary()["alpha"]["effective"], "half_turn");
  // Every taught orientation, including those with alpha* within 20 deg of +90 deg, where the
  // half-turn alpha of the turned view wraps to the other end of (-90, 90]: the error is the turn.
  int across_the_wrap = 0;
  for (double rz0 = 0; rz0 < 180; rz0 += 10) {
    const double e = AlphaError("full_turn", blob, rz0, 20);
    EXPECT_NEAR(e, 20, 1.0) << "taught at rz " << rz0;
    EXPECT_NEAR(AlphaError("half_turn", blob, rz0, 20), e, 1e-9) << "the fallback is half turn";
    across_the_wrap += TaughtAlphaDeg(blob, rz0) + 20 > 90;
  }
  EXPECT_GE(across_the_wrap, 1);
}

// An asymmetric target keeps full turn: no warning, and a half turn reads as 180 deg, where the
// half-turn rule folds it to 0.
TEST(AlphaReferenceLaw, AnAsymmetricTargetUsesTheFullTurn) {
  const GrayImage texture = test::SmoothTexture(256);
  std::unique_ptr<ServoLaw> law;
  const double e = AlphaError("full_turn", texture, 10, 150, &law);
  EXPECT_TRUE(law->Warnings().empty());
  EXPECT_EQ(law->Summary()["alpha"]["effective"], "full_turn");
  EXPECT_NEAR(e, 150, 2.0);
  EXPECT_NEAR(AlphaError("half_turn", texture, 10, 150), -30, 2.0);
  EXPECT_NEAR(AlphaError("full_turn_visp", texture, 10, 150), 150, 2.0);
}

}  // namespace
}  // namespace pmvs
