// The servo loop end to end on the MuJoCo testbed: shortened versions of the paper's three
// experiments (moments law), and the baselines (luminance, hybrid). Each run is checked against
// the simulator's ground truth, the camera pose, not against the law's own numbers.
#include "loop/servo_run.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <ostream>
#include <sstream>

#include <gtest/gtest.h>

#include "scenario/scenario.h"
#include "test_support.h"

namespace pmvs {
namespace {

struct Trace {
  std::vector<double> e;  // feature error norm per frame
  double t0_mm = 0, r0_deg = 0;
};

// The error norm and initial pose error, read back from log.csv.
Trace ReadTrace(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream hs(line);
  for (std::string c; std::getline(hs, c, ',');) header.push_back(c);
  auto col = [&](const std::string& n) {
    return static_cast<int>(std::find(header.begin(), header.end(), n) - header.begin());
  };
  Trace t;
  bool first = true;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ls(line);
    for (std::string c; std::getline(ls, c, ',');) cells.push_back(c);
    t.e.push_back(std::stod(cells[col("error_norm")]));
    if (first) {
      t.t0_mm = std::hypot(std::stod(cells[col("pose_tx_mm")]), std::stod(cells[col("pose_ty_mm")]),
                           std::stod(cells[col("pose_tz_mm")]));
      t.r0_deg = std::hypot(std::stod(cells[col("pose_rx_deg")]),
                            std::stod(cells[col("pose_ry_deg")]),
                            std::stod(cells[col("pose_rz_deg")]));
      first = false;
    }
  }
  return t;
}

// "Without oscillation": the largest rise of |e| from one frame to the next, relative to |e| at
// the start. An exponential decrease has none; an oscillating servo rises by a large fraction.
double LargestRise(const std::vector<double>& e) {
  double rise = 0;
  for (size_t i = 1; i < e.size(); ++i) rise = std::max(rise, (e[i] - e[i - 1]) / e.front());
  return rise;
}

RunResult RunScenario(const std::string& scenario, std::vector<std::string> sets,
                      const std::string& tag, bool small = true) {
  if (small) {
    sets.push_back("camera.width=320");
    sets.push_back("camera.height=240");
  }
  const Scenario sc = LoadScenario(test::SourcePath(scenario), sets);
  RunOptions opt;
  opt.out_dir = test::ScratchDir(tag);
  opt.progress = false;
  opt.write_frames = false;
  return RunServo(sc, opt);
}

double FinalMm(const RunResult& r) {
  return r.summary["final_pose_error"]["translation_norm_mm"].get<double>();
}
double FinalDeg(const RunResult& r) {
  return r.summary["final_pose_error"]["rotation_norm_deg"].get<double>();
}

struct PaperCase {
  const char* scenario;
  int iterations;
  double max_mm, max_deg;  // what the shortened run must reach
  bool small;              // 320x240 instead of the scenario's 640x480
  double max_rise;         // largest allowed frame-to-frame rise of |e|, relative to |e0|
};

// The test's name shows the scenario, not gtest's byte dump of the struct (which holds a pointer).
void PrintTo(const PaperCase& c, std::ostream* os) { *os << c.scenario; }

class PaperScenarioTest : public ::testing::TestWithParam<PaperCase> {};

TEST_P(PaperScenarioTest, ShortenedRunDecreasesWithoutOscillationAndConverges) {
  const PaperCase& c = GetParam();
  const RunResult r = RunScenario(
      c.scenario, {"servo.max_iterations=" + std::to_string(c.iterations)}, "paper", c.small);
  const Trace t = ReadTrace(r.out_dir + "/log.csv");
  std::printf("[run] %s: %s after %d frames, %.3f mm %.4f deg (start %.0f mm %.1f deg), "
              "largest rise of |e| %.2e of |e0|\n",
              c.scenario, RunStatusName(r.status), r.iterations, FinalMm(r), FinalDeg(r), t.t0_mm,
              t.r0_deg, LargestRise(t.e));
  EXPECT_TRUE(r.status == RunStatus::kConverged || r.status == RunStatus::kSettled ||
              r.status == RunStatus::kMaxIterations)
      << RunStatusName(r.status);
  EXPECT_LT(FinalMm(r), c.max_mm);
  EXPECT_LT(FinalDeg(r), c.max_deg);
  EXPECT_GT(t.t0_mm, 100 * c.max_mm);  // the start really was far away
  EXPECT_LT(t.e.back(), 1e-2 * t.e.front());
  EXPECT_LT(LargestRise(t.e), c.max_rise);
}

// Shortened: fewer frames than the shipped scenarios, and 320x240 where that does not change the
// outcome; the full runs reach 0.01-0.02 mm (README table). B2 stays at 640x480: its start is
// at the edge of the convergence domain, and at 320x240 it diverges. Nor does B2's |e| fall
// monotonically: around frame 50 the texture's second-order moments pass near isotropy, where
// alpha = atan2(2 mu11, mu20 - mu02) / 2 is ill-defined, and e_alpha jumps by ~1.2 rad in one
// frame before the servo recovers (README, "The paper's experiments"): that one rise is 1.33
// |e0| (measured), so B2's bound is 2 |e0|, which a servo that oscillates would exceed.
INSTANTIATE_TEST_SUITE_P(
    Paper, PaperScenarioTest,
    ::testing::Values(PaperCase{"scenarios/paper_sim_6dof.yaml", 600, 1.0, 0.1, true, 0.02},
                      PaperCase{"scenarios/paper_b1_4dof.yaml", 1200, 1.0, 0.1, true, 0.02},
                      PaperCase{"scenarios/paper_b2_6dof.yaml", 600, 1.0, 0.1, false, 2.0}));

// The far run at the paper's 640x480 and the law's own gain (30): the gantry meets a joint limit
// after 121 frames, 884 mm off, as docs/paper_experiments/results.csv records (at 320x240 the same
// start settles).
TEST(BaselinesTest, LuminanceConvergesOnViSPsExampleAndFailsFromThePapersDisplacement) {
  const RunResult ok = RunScenario("scenarios/visp_photometric_example.yaml", {}, "lum_ok");
  EXPECT_EQ(ok.status, RunStatus::kConverged) << ok.summary["message"];
  EXPECT_LT(FinalMm(ok), 0.5);
  const RunResult far =
      RunScenario("scenarios/paper_sim_6dof.yaml",
                  {"servo.law=luminance", "servo.max_iterations=300"}, "lum_far", false);
  EXPECT_NE(far.status, RunStatus::kConverged);
  EXPECT_GT(FinalMm(far), 50.0);
}

TEST(BaselinesTest, HybridSwitchesAndEndsMoreAccurateThanMoments) {
  const std::vector<std::string> sets = {"servo.max_iterations=1000"};
  const RunResult m = RunScenario("scenarios/paper_sim_6dof.yaml", sets, "moments");
  std::vector<std::string> hs = sets;
  hs.push_back("servo.law=hybrid");
  const RunResult h = RunScenario("scenarios/paper_sim_6dof.yaml", hs, "hybrid");
  std::printf("[run] moments %.4f mm, hybrid %.4f mm (switch at %d)\n", FinalMm(m), FinalMm(h),
              h.summary["law_details"]["switch_iteration"].get<int>());
  EXPECT_TRUE(h.summary["law_details"]["switched"].get<bool>());
  EXPECT_GT(h.summary["law_details"]["switch_iteration"].get<int>(), 0);
  // Measured: 0.0033 mm against 0.070 mm; more accurate means at least 5 times here.
  EXPECT_LT(FinalMm(h), 0.2 * FinalMm(m));
}

}  // namespace
}  // namespace pmvs
