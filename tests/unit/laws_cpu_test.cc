// Every registered servo law in a loop without GL (tests/support/cpu_loop.h: a ray-cast camera,
// the run's stop policy, exact camera motion): it converges from a small displacement, and the
// law-side stop statuses come out of the same loop. The target is the shipped natural texture,
// 0.4 m wide, at Z* = 0.8 m turned 10 deg about the optical axis, seen at 160 x 120.
#include <cstdio>

#include <gtest/gtest.h>

#include "cpu_loop.h"
#include "io/image_io.h"
#include "test_support.h"

namespace pmvs {
namespace {

const test::CpuScene& Scene() {
  static const test::CpuScene s = [] {
    test::CpuScene c;
    c.texture = ReadGrayImage(test::SourcePath("textures/natural.png"));
    return c;
  }();
  return s;
}

const Eigen::Isometry3d kDesired = test::TargetPose({0, 0, 0.8}, {0, 0, 10});

// Initial pose: the scenario convention, (R(dR) R*, t* + dT).
Eigen::Isometry3d Initial(const Eigen::Vector3d& dT, const Eigen::Vector3d& dR_deg) {
  Eigen::Isometry3d T = test::TargetPose(Eigen::Vector3d::Zero(), dR_deg);
  T.linear() = T.linear() * kDesired.linear();
  T.translation() = kDesired.translation() + dT;
  return T;
}

class LawsCpu : public ::testing::TestWithParam<std::string> {};

TEST_P(LawsCpu, ConvergesFromASmallDisplacement) {
  ServoConfig c;
  c.law = GetParam();
  c.max_iterations = 900;
  const test::CpuRun r =
      test::RunCpuLoop(c, Scene(), kDesired, Initial({0.01, -0.008, 0.02}, {1.5, -1, 3}));
  std::printf("[law] %-16s %s (%s) after %d frames: %.3f mm, %.4f deg, |e| %.2e -> %.2e\n",
              c.law.c_str(), RunStatusName(r.verdict.status), r.verdict.rule.c_str(), r.iterations,
              r.final_t_mm, r.final_r_deg, r.errors.front(), r.errors.back());
  EXPECT_TRUE(r.verdict.status == RunStatus::kConverged || r.verdict.status == RunStatus::kSettled)
      << RunStatusName(r.verdict.status) << ": " << r.verdict.message;
  EXPECT_LT(r.final_t_mm, 1.0);
  EXPECT_LT(r.final_r_deg, 0.1);
  EXPECT_LT(r.errors.back(), 0.05 * r.errors.front());
}

std::vector<std::string> LawNames() {
  std::vector<std::string> names;
  for (const ServoLawInfo& l : ServoLawRegistry()) names.push_back(l.name);
  return names;
}

INSTANTIATE_TEST_SUITE_P(Registry, LawsCpu, ::testing::ValuesIn(LawNames()),
                         [](const auto& info) { return info.param; });

TEST(LawsCpuStatus, TargetMostlyOutOfViewIsLostAtTheFirstFrame) {
  ServoConfig c;
  const test::CpuRun r = test::RunCpuLoop(c, Scene(), kDesired, Initial({0.6, 0, 0}, {0, 0, 0}));
  EXPECT_EQ(r.verdict.status, RunStatus::kTargetLost) << r.verdict.message;
  EXPECT_EQ(r.iterations, 0);
}

TEST(LawsCpuStatus, TwoFeaturesForSixDofAreSingular) {
  ServoConfig c;
  c.features = {"xn", "yn"};
  const test::CpuRun r = test::RunCpuLoop(c, Scene(), kDesired, Initial({0.01, 0, 0}, {0, 0, 0}));
  EXPECT_EQ(r.verdict.status, RunStatus::kSingular) << r.verdict.message;
}

// The dof mask reaches the loop: with only vx, vy, vz, wz controlled (experiment B1's mask) from
// a displacement in those, the camera never turns about x or y.
TEST(LawsCpuStatus, TheDofMaskKeepsTheOtherDofStill) {
  ServoConfig c;
  c.features = {"xn", "yn", "an", "alpha"};
  c.dof = {"vx", "vy", "vz", "wz"};
  c.max_iterations = 900;
  const test::CpuRun r = test::RunCpuLoop(c, Scene(), kDesired, Initial({0.01, 0.01, 0.02}, {0, 0, 4}));
  EXPECT_TRUE(r.verdict.status == RunStatus::kConverged || r.verdict.status == RunStatus::kSettled)
      << r.verdict.message;
  EXPECT_LT(r.final_t_mm, 1.0);
  EXPECT_LT(r.final_r_deg, 0.1);
}

}  // namespace
}  // namespace pmvs
