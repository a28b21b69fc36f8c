// Observers of a run (loop/frame_observer.h): an observer given in RunOptions::observers sees the
// taught view once, every logged frame once and in order, with the command and pose error that
// log.csv records for it, the depth when the run renders it, and the end; on the ray-cast plant,
// whose images and depth are checked against the plant's own render at the same pose.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "loop/frame_observer.h"
#include "loop/servo_run.h"
#include "plant/servo_plant.h"
#include "scenario/scenario.h"
#include "scenario/scenario_poses.h"

namespace pmvs {
namespace {

struct Collector : FrameObserver {
  int taught = 0, ended = 0;
  GrayImage desired;
  std::vector<int> iterations;
  std::vector<double> error_norms, tx_mm;
  std::vector<bool> had_depth;
  std::vector<Eigen::Isometry3d> poses;
  std::vector<GrayImage> images;
  std::vector<DepthImage> depths;
  bool last_stopping = false;
  void Taught(const GrayImage& d, const DepthImage*) override { ++taught, desired = d; }
  void Observed(const ObservedFrame& f) override {
    iterations.push_back(f.iteration);
    error_norms.push_back(f.command->error_norm);
    tx_mm.push_back(f.record->pose.translation_mm(0));
    had_depth.push_back(f.depth != nullptr);
    poses.push_back(f.camera_pose);
    if (images.size() < 3) {
      images.push_back(*f.image);
      if (f.depth) depths.push_back(*f.depth);
    }
    last_stopping = f.stopping;
  }
  void Ended(const GrayImage&) override { ++ended; }
};

const CsvLog::TableColumn& Column(const RunResult& r, const std::string& name) {
  for (const CsvLog::TableColumn& c : r.log) {
    if (c.name == name) return c;
  }
  throw std::runtime_error("no column " + name);
}

RunResult RunObserved(const std::vector<std::string>& sets, Collector& c) {
  RunOptions o;
  o.write_files = false;
  o.progress = false;
  o.keep_log = true;
  o.render_depth = std::find(sets.begin(), sets.end(), "depth") != sets.end();
  o.observers = {&c};
  std::vector<std::string> s = {"robot.model=raycast", "camera.width=160", "camera.height=120",
                                "servo.max_iterations=40"};
  for (const std::string& x : sets)
    if (x != "depth") s.push_back(x);
  return RunServo(LoadDefaultScenario(s), o);
}

TEST(FrameObserver, SeesEveryLoggedFrameWithItsCommandAndPose) {
  Collector c;
  const RunResult r = RunObserved({}, c);
  EXPECT_EQ(c.taught, 1);
  EXPECT_EQ(c.ended, 1);
  const CsvLog::TableColumn& it = Column(r, "iteration");
  const CsvLog::TableColumn& err = Column(r, "error_norm");
  const CsvLog::TableColumn& tx = Column(r, "pose_tx_mm");
  ASSERT_EQ(c.iterations.size(), it.numbers.size());
  ASSERT_GT(c.iterations.size(), 30u);
  for (size_t i = 0; i < c.iterations.size(); ++i) {
    EXPECT_EQ(c.iterations[i], static_cast<int>(it.numbers[i])) << i;
    EXPECT_NEAR(c.error_norms[i], err.numbers[i], 1e-9 * (1 + std::abs(err.numbers[i]))) << i;
    EXPECT_NEAR(c.tx_mm[i], tx.numbers[i], 1e-6) << i;
    EXPECT_FALSE(c.had_depth[i]);
  }
  EXPECT_EQ(c.last_stopping, r.status != RunStatus::kMaxIterations);

  // The images are the plant's own at the observed poses.
  const Scenario sc = LoadDefaultScenario({"robot.model=raycast", "camera.width=160",
                                           "camera.height=120"});
  std::unique_ptr<ServoPlant> p = MakeServoPlant(sc);
  p->PlaceCamera(p->world_T_target() * DesiredTargetPose(sc).inverse());
  EXPECT_EQ((p->RenderGray() - c.desired).abs().maxCoeff(), 0.0f);
  for (size_t i = 0; i < c.images.size(); ++i) {
    p->PlaceCamera(c.poses[i]);
    EXPECT_EQ((p->RenderGray() - c.images[i]).abs().maxCoeff(), 0.0f) << i;
  }
}

TEST(FrameObserver, SeesTheDepthWhenTheRunRendersIt) {
  Collector c;
  RunObserved({"depth"}, c);
  ASSERT_FALSE(c.had_depth.empty());
  for (bool d : c.had_depth) EXPECT_TRUE(d);
  const Scenario sc = LoadDefaultScenario({"robot.model=raycast", "camera.width=160",
                                           "camera.height=120"});
  std::unique_ptr<ServoPlant> p = MakeServoPlant(sc);
  for (size_t i = 0; i < c.depths.size(); ++i) {
    p->PlaceCamera(c.poses[i]);
    GrayImage g;
    DepthImage d;
    p->RenderGrayDepth(&g, &d);
    EXPECT_EQ((d - c.depths[i]).abs().maxCoeff(), 0.0f) << i;
  }
}

}  // namespace
}  // namespace pmvs
