// Every registered law with each servo.depth (docs/domain.md, "Depth") from the paper's 6-DOF
// pose through the real servo loop on the ray-cast plant, at 320 x 240, each law at its reference
// tuning, its defaults (summary.json's interaction: dom's mean, the others' desired): every mode
// arrives as servo.depth: plane does, its final error within 10 % of plane's (or 0.05 um, below
// which the stop rule, not the depth, sets it). Each image's interaction matrix takes its own
// image's depth, so a mode that measures the depth of an image whose L the law does not use gives
// plane's run exactly.
#include <cstdio>
#include <map>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "control/servo_law.h"
#include "run_support.h"
#include "test_support.h"

namespace pmvs {
namespace {

struct ModeCase {
  std::string law, depth;
};

std::vector<ModeCase> Cases() {
  std::vector<ModeCase> out;
  for (const ServoLawInfo& law : ServoLawRegistry()) {
    for (const char* depth : {"desired", "current", "mean"}) out.push_back({law.name, depth});
  }
  return out;
}

test::RunOutcome RunWithDepth(const std::string& law, const std::string& depth) {
  std::vector<std::string> sets = {"robot.model=raycast", "camera.width=320", "camera.height=240",
                                   "output.frame_every=0", "servo.law=" + law,
                                   "servo.depth=" + depth};
  return test::RunQuiet(LoadDefaultScenario(sets), law + "_" + depth);
}

class DepthModesRaycast : public ::testing::TestWithParam<ModeCase> {};

TEST_P(DepthModesRaycast, ArrivesAsThePlaneDoes) {
  static std::map<std::string, test::RunOutcome> plane;
  const ModeCase& c = GetParam();
  if (!plane.count(c.law)) plane[c.law] = RunWithDepth(c.law, "plane");
  const test::RunOutcome& p = plane[c.law];
  const test::RunOutcome o = RunWithDepth(c.law, c.depth);
  const nlohmann::json s = nlohmann::json::parse(test::Slurp(o.dir + "/summary.json"));
  std::printf("[depth] %-16s %-7s %s after %d frames, %.3g mm (plane: %s after %d, %.3g mm)\n",
              c.law.c_str(), c.depth.c_str(), o.status.c_str(), o.iterations, o.t_mm.norm(),
              p.status.c_str(), p.iterations, p.t_mm.norm());
  EXPECT_EQ(s["depth"], c.depth);
  EXPECT_EQ(s["interaction"], c.law == "dom" ? "mean" : "desired");
  EXPECT_EQ(o.status, p.status);
  EXPECT_TRUE(s["success"].get<bool>()) << s["message"];
  EXPECT_LE(o.t_mm.norm(), std::max(1.1 * p.t_mm.norm(), p.t_mm.norm() + 5e-5));
}

INSTANTIATE_TEST_SUITE_P(EveryLaw, DepthModesRaycast, ::testing::ValuesIn(Cases()),
                         [](const auto& info) { return info.param.law + "_" + info.param.depth; });

}  // namespace
}  // namespace pmvs
