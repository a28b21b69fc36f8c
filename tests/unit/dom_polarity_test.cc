// servo.dom.polarity and servo.dom.preset (docs/direct_laws.md, "Polarity", "Presets"), on
// ray-cast images (core/plane_warp.h) of the tests' smooth texture: bright blobs on a black
// background, as pmvs's targets are.
//   - With polarity inverted, Krawtchouk's p and Hahn's alpha, beta equal the public
//     implementation's rule ("Parameters from the image") computed here directly on 1 - I / 255:
//     the grid's marginals, their centroids, the 99.73 % window and the log-linear scale; and the
//     Hahn weight is placed near the flat end, not narrow as from I.
//   - Tchebichef's twist is the same in both polarities (its basis is fixed: the constant image's
//     moments cancel in s - s*, its gradient is zero), to 1e-12 m/s and rad/s in each component.
//   - A preset sets its keys and keys beside it override; the exponential schedule's order is
//     round(min + (max - min) exp(-10 e / (e0 - e))) of each frame's error.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "control/servo_law.h"
#include "core/plane_warp.h"
#include "core/pose.h"
#include "scenario/scenario.h"
#include "test_support.h"

namespace pmvs {
namespace {

// 160 x 120, fovy 45 deg; the border of servo.dom.border_px's default, 10.
const Intrinsics kK{144.85, 144.85, 79.5, 59.5};
constexpr int kBorder = 10;

Eigen::Isometry3d Pose(double rx, double ry, double rz, Eigen::Vector3d t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = RotationXYZ(rx, ry, rz);
  T.translation() = t;
  return T;
}

const Eigen::Isometry3d kDesired = Pose(0, 0, 0.2, {0, 0, 0.8});
const Eigen::Isometry3d kCurrent = Pose(0.05, -0.04, 0.3, {0.03, -0.02, 0.85});

// An 8-bit image (integer gray levels, as a camera gives), so that 255 - I is exact in float.
GrayImage Render(const Eigen::Isometry3d& c_T_o) {
  static const GrayImage tex = test::SmoothTexture(256);
  PlaneWarpOptions o;
  o.width = 160;
  o.height = 120;
  o.supersample = 2;
  return WarpPlane(tex, 0.4, c_T_o, kK, o).round();
}

struct Law {
  explicit Law(const std::vector<std::string>& sets) {
    std::vector<std::string> all = {"servo.law=dom", "servo.interaction=mean"};
    all.insert(all.end(), sets.begin(), sets.end());
    law = MakeServoLaw(LoadDefaultScenario(all).servo);
    law->Teach(Render(kDesired), kK, PlaneFromPose(kDesired));
  }
  ServoCommand Step(const Eigen::Isometry3d& c_T_o) {
    const GrayImage img = Render(c_T_o);
    ServoFrame f;
    f.image = &img;
    f.k = kK;
    f.iteration = frame++;
    f.true_plane = PlaneFromPose(c_T_o);
    return law->Step(f);
  }
  std::unique_ptr<ServoLaw> law;
  int frame = 0;
};

// The public implementation's placement, on 1 - I / 255 over the grid (the image minus the
// border), one axis: the centroids of the two images' marginals, their mean normalised by N - 1
// (kept half a step inside the ends), and for Hahn the mean of the two images' scales.
struct Axis {
  double xc = 0, t = 0;
};

Eigen::VectorXd InvertedMarginal(const GrayImage& I, bool columns) {
  const int nx = I.cols() - 2 * kBorder, ny = I.rows() - 2 * kBorder;
  Eigen::VectorXd m = Eigen::VectorXd::Zero(columns ? nx : ny);
  for (int v = 0; v < ny; ++v)
    for (int u = 0; u < nx; ++u)
      m(columns ? u : v) += 1.0 - I(v + kBorder, u + kBorder) / 255.0;
  return m;
}

double Centroid(const Eigen::VectorXd& m) {
  double s = 0;
  for (int i = 0; i < m.size(); ++i) s += i * m(i);
  return s / m.sum();
}

// The half width of the window about c that first holds more than 99.73 % of m, its wider side.
int Spread(const Eigen::VectorXd& m, int c) {
  const int N = static_cast<int>(m.size());
  double held = m(c);
  int left = 0, right = 0;
  for (int i = 1; i <= N && held <= 0.9973 * m.sum(); ++i) {
    if (c + i < N) held += m(c + i), ++right;
    if (c - i >= 0) held += m(c - i), ++left;
  }
  return std::max(left, right);
}

// ln t through (3 sqrt(N xc (1 - xc)), ln(20 (N - 1))) and (N - 1, ln 0.01), linear in the spread.
double Scale(int spread, int N, double xc) {
  const double s1 = 3 * std::sqrt(N * xc * (1 - xc)), s2 = N - 1;
  const double l1 = std::log(20.0 * (N - 1)), l2 = std::log(0.01);
  return std::exp(l1 + (spread - s1) * (l2 - l1) / (s2 - s1));
}

Axis Rule(const GrayImage& cur, const GrayImage& des, bool columns) {
  const Eigen::VectorXd mc = InvertedMarginal(cur, columns), md = InvertedMarginal(des, columns);
  const int N = static_cast<int>(mc.size());
  Axis a;
  a.xc = std::clamp(0.5 * (Centroid(mc) + Centroid(md)) / (N - 1), 0.5 / N, 1 - 0.5 / N);
  const int c = static_cast<int>(std::lround(a.xc * (N - 1)));
  a.t = 0.5 * (Scale(Spread(mc, c), N, a.xc) + Scale(Spread(md, c), N, a.xc));
  return a;
}

TEST(DomPolarity, InvertedPlacesTheParametersFromOneMinusI) {
  const GrayImage cur = Render(kCurrent), des = Render(kDesired);
  int dark = 0;
  for (int i = 0; i < cur.size(); ++i) dark += cur.data()[i] < 3;
  std::printf("[dom] pixels below 3 gray levels: %.0f %%\n", 100.0 * dark / cur.size());
  const Axis x = Rule(cur, des, true), y = Rule(cur, des, false);

  const ServoCommand hi = Law({"servo.dom.family=hahn", "servo.dom.polarity=inverted"}).Step(kCurrent);
  ASSERT_EQ(hi.status, LawStatus::kOk) << hi.message;
  ASSERT_EQ(hi.s.size(), 5);  // order, alpha_x, beta_x, alpha_y, beta_y
  const double want[4] = {x.xc * x.t, (1 - x.xc) * x.t, y.xc * y.t, (1 - y.xc) * y.t};
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(hi.s(i + 1), want[i], 1e-6 * want[i]) << i;

  const ServoCommand hd = Law({"servo.dom.family=hahn", "servo.dom.polarity=direct"}).Step(kCurrent);
  ASSERT_EQ(hd.status, LawStatus::kOk) << hd.message;
  const double inv_x = hi.s(1) + hi.s(2), inv_y = hi.s(3) + hi.s(4);
  const double dir_x = hd.s(1) + hd.s(2), dir_y = hd.s(3) + hd.s(4);
  std::printf("[dom] Hahn alpha + beta, x and y: inverted %.2f %.2f, direct %.1f %.1f\n", inv_x,
              inv_y, dir_x, dir_y);
  // The flat end: from 1 - I the image fills the grid, so the weight is nearly Tchebichef's
  // (alpha + beta near 0.01 at a full-grid spread), far wider than the one placed from I.
  EXPECT_LT(inv_x, 0.1 * dir_x);
  EXPECT_LT(inv_y, 0.1 * dir_y);

  const ServoCommand ki =
      Law({"servo.dom.family=krawtchouk", "servo.dom.polarity=inverted"}).Step(kCurrent);
  ASSERT_EQ(ki.status, LawStatus::kOk) << ki.message;
  ASSERT_EQ(ki.s.size(), 3);  // order, p_x, p_y
  EXPECT_NEAR(ki.s(1), x.xc, 1e-9);
  EXPECT_NEAR(ki.s(2), y.xc, 1e-9);
  std::printf("[dom] Krawtchouk p inverted %.4f %.4f (rule %.4f %.4f)\n", ki.s(1), ki.s(2), x.xc,
              y.xc);
}

TEST(DomPolarity, TchebichefTwistIsTheSameInBothPolarities) {
  Law direct({"servo.dom.family=tchebichef", "servo.dom.polarity=direct"});
  Law inverted({"servo.dom.family=tchebichef", "servo.dom.polarity=inverted"});
  // Frames along a path toward the goal, so that the order and the stall growth move too.
  for (int i = 0; i < 6; ++i) {
    const double w = 1 - 0.15 * i;
    const Eigen::Isometry3d P =
        Pose(0.05 * w, -0.04 * w, 0.2 + 0.1 * w, {0.03 * w, -0.02 * w, 0.8 + 0.05 * w});
    const ServoCommand a = direct.Step(P), b = inverted.Step(P);
    ASSERT_EQ(a.status, LawStatus::kOk) << a.message;
    ASSERT_EQ(b.status, LawStatus::kOk) << b.message;
    EXPECT_EQ(a.s(0), b.s(0));  // the order
    // The twist in m/s and rad/s; the difference is the rounding of the constant image's sums,
    // which cancel in s - s* (a few 1e-12 of |v|).
    const double diff = (a.v - b.v).cwiseAbs().maxCoeff();
    std::printf("[dom] Tchebichef frame %d order %.0f: |v| %.4f, max |v_direct - v_inverted| "
                "%.2e (%.2e of |v|)\n",
                i, a.s(0), a.v.norm(), diff, (a.v - b.v).norm() / a.v.norm());
    EXPECT_LT(diff, 1e-12);
  }
}

TEST(DomPreset, APresetSetsItsKeysAndKeysBesideItOverride) {
  auto dom = [](const std::vector<std::string>& sets) {
    std::vector<std::string> all = {"servo.law=dom"};
    all.insert(all.end(), sets.begin(), sets.end());
    return ToJson(LoadDefaultScenario(all))["servo"]["dom"];
  };
  // The defaults: the public implementation's polarity and its parameters of 2022-11.
  const auto def = dom({});
  EXPECT_EQ(def["preset"], "2022_11");
  EXPECT_EQ(def["polarity"], "inverted");
  EXPECT_EQ(def["order_schedule"], "exponential");
  EXPECT_EQ(def["order_min"], 4);
  EXPECT_EQ(def["order_max"], 8);
  EXPECT_EQ(def["order_cap"], 24);
  EXPECT_EQ(def["gain"], 0.5);
  const auto pmvs = dom({"servo.dom.preset=pmvs"});
  EXPECT_EQ(pmvs["order_schedule"], "rational");
  EXPECT_EQ(pmvs["order_cap"], 20);
  EXPECT_EQ(pmvs["polarity"], "inverted");  // not a preset key
  const auto head = dom({"servo.dom.preset=head"});
  EXPECT_EQ(head["order_min"], 6);
  EXPECT_EQ(head["order_max"], 16);
  EXPECT_EQ(head["order_epsilon"], 1e-3);
  EXPECT_EQ(head["gain"], 0.03);
  EXPECT_EQ(head["order_growth"], 1.0);
  const auto nov = dom({"servo.dom.preset=2022_11", "servo.dom.order_max=6"});
  EXPECT_EQ(nov["order_schedule"], "exponential");
  EXPECT_EQ(nov["order_min"], 4);
  EXPECT_EQ(nov["order_max"], 6);  // the key beside the preset
  EXPECT_EQ(nov["order_growth"], 1.2);
  const auto may = dom({"servo.dom.order_max=12", "servo.dom.preset=2023_05"});
  EXPECT_EQ(may["order_max"], 12);  // wherever the key is written
  EXPECT_EQ(may["gain"], 0.03);
}

TEST(DomPreset, ExponentialScheduleOrderFollowsEachFramesError) {
  // No stall growth, so that order_max stays 8: the order is the schedule's alone.
  Law law({"servo.dom.family=tchebichef", "servo.dom.preset=2022_11", "servo.dom.order_growth=1"});
  double e0 = 0;
  for (int i = 0; i < 8; ++i) {
    const double w = 1 - 0.13 * i;
    const ServoCommand c =
        law.Step(Pose(0.05 * w, -0.04 * w, 0.2 + 0.1 * w, {0.03 * w, -0.02 * w, 0.8 + 0.05 * w}));
    ASSERT_EQ(c.status, LawStatus::kOk) << c.message;
    const double e = c.error_norm * c.error_norm;
    if (i == 0) e0 = e;
    const double t = e < e0 ? std::exp(-10 * e / (e0 - e)) : 0.0;
    std::printf("[dom] exponential schedule frame %d: e / e0 %.3f, order %.0f\n", i, e / e0, c.s(0));
    EXPECT_EQ(c.s(0), std::lround(4 + 4 * t)) << i;
  }
}

}  // namespace
}  // namespace pmvs
