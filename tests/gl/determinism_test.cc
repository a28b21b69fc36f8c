// Determinism (docs/reliability.md): the same scenario and seed give byte-identical log.csv files,
// with and without seeded sensor noise; a different noise seed gives a different log (the noise is
// real).
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "test_support.h"

namespace pmvs {
namespace {

namespace fs = std::filesystem;

// One short run of the default scenario at 320x240; returns log.csv's bytes.
std::string RunLog(const std::string& dir, const std::vector<std::string>& sets) {
  std::string cmd = "\"" + test::PmvsBinary() + "\" run --quiet --no-frames --out \"" + dir +
                    "\" --set camera.width=320 --set camera.height=240 --set servo.max_iterations=40";
  for (const std::string& s : sets) cmd += " --set " + s;
  cmd += " >\"" + dir + ".txt\" 2>&1";
  const int rc = std::system(cmd.c_str());
  EXPECT_TRUE(WIFEXITED(rc) && (WEXITSTATUS(rc) == 0 || WEXITSTATUS(rc) == 1))
      << cmd << "\n" << test::Slurp(dir + ".txt");
  const std::string log = test::Slurp(dir + "/log.csv");
  EXPECT_GT(std::count(log.begin(), log.end(), '\n'), 40) << test::Slurp(dir + ".txt");
  return log;
}

TEST(Determinism, SameScenarioGivesIdenticalLogBytes) {
  const std::string dir = test::ScratchDir("determinism");
  const std::string a = RunLog(dir + "/a", {}), b = RunLog(dir + "/b", {});
  EXPECT_EQ(a.size(), b.size());
  EXPECT_TRUE(a == b) << "log.csv differs between two identical runs";
  fs::remove_all(dir);
}

TEST(Determinism, SameNoiseSeedGivesIdenticalLogBytes) {
  const std::string dir = test::ScratchDir("determinism_noise");
  const std::vector<std::string> noise = {"perturbations.sensor.noise_sigma=2",
                                          "perturbations.sensor.seed=7"};
  const std::string a = RunLog(dir + "/a", noise), b = RunLog(dir + "/b", noise);
  EXPECT_EQ(a.size(), b.size());
  EXPECT_TRUE(a == b) << "log.csv differs between two runs with the same noise seed";
  const std::string c =
      RunLog(dir + "/c", {"perturbations.sensor.noise_sigma=2", "perturbations.sensor.seed=8"});
  EXPECT_FALSE(a == c) << "another noise seed gave the same log: is the noise applied?";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace pmvs
