// Helpers for the tests that run the servo loop in-process (tests/gl, tests/robustness): one quiet
// run into a scratch folder, its final pose error, and the per-frame pose error from log.csv.
// Header-only: test_support.cc also serves the math tests, which do not link the simulator.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "loop/servo_run.h"
#include "scenario/scenario.h"
#include "test_support.h"

namespace pmvs::test {

struct RunOutcome {
  std::string status;
  std::string dir;                // the run's output folder
  Eigen::Vector3d t_mm, r_deg;    // final pose error, per axis
  int iterations = 0;
};

// Runs s without frames or progress into a fresh scratch folder and prints one summary line.
inline RunOutcome RunQuiet(const Scenario& s, const std::string& tag) {
  RunOptions o;
  o.out_dir = ScratchDir(tag);
  o.progress = false;
  o.write_frames = false;
  const RunResult r = RunServo(s, o);
  const auto& e = r.summary["final_pose_error"];
  RunOutcome out;
  out.status = r.summary["status"];
  out.dir = o.out_dir;
  for (int i = 0; i < 3; ++i) {
    out.t_mm(i) = e["translation_mm"][i];
    out.r_deg(i) = e["rotation_deg"][i];
  }
  out.iterations = r.iterations;
  std::printf("  %-24s %-15s t = [%8.3f %8.3f %8.3f] mm  r = [%7.4f %7.4f %7.4f] deg  %d it\n",
              s.name.c_str(), out.status.c_str(), out.t_mm(0), out.t_mm(1), out.t_mm(2),
              out.r_deg(0), out.r_deg(1), out.r_deg(2), out.iterations);
  return out;
}

// Pose error norms per frame (mm, deg) from a run's log.csv; empty when the columns are missing.
struct PoseTrace {
  std::vector<double> t_mm, r_deg;
};
inline PoseTrace ReadPoseTrace(const std::string& dir) {
  std::ifstream in(dir + "/log.csv");
  std::string line;
  std::getline(in, line);
  std::vector<std::string> head;
  {
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) head.push_back(c);
  }
  const auto col = [&](const std::string& n) {
    return static_cast<int>(std::find(head.begin(), head.end(), n) - head.begin());
  };
  const int tx = col("pose_tx_mm"), rx = col("pose_rx_deg");
  PoseTrace p;
  if (std::max(tx, rx) + 2 >= static_cast<int>(head.size())) return p;
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) v.push_back(std::atof(c.c_str()));
    if (static_cast<int>(v.size()) <= std::max(tx, rx) + 2) continue;
    p.t_mm.push_back(std::hypot(v[tx], v[tx + 1], v[tx + 2]));
    p.r_deg.push_back(std::hypot(v[rx], v[rx + 1], v[rx + 2]));
  }
  return p;
}

// One column of a run's log.csv as its cells (empty when the file or the column is missing).
inline std::vector<std::string> CsvColumn(const std::string& path, const std::string& name) {
  std::ifstream in(path);
  std::string line;
  std::vector<std::string> out;
  if (!std::getline(in, line)) return out;
  std::vector<std::string> head;
  std::stringstream hs(line);
  for (std::string c; std::getline(hs, c, ',');) head.push_back(c);
  const auto at = std::find(head.begin(), head.end(), name);
  if (at == head.end()) return out;
  const size_t k = static_cast<size_t>(at - head.begin());
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    if (cells.size() > k) out.push_back(cells[k]);
  }
  return out;
}

}  // namespace pmvs::test
