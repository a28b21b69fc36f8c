// Runs that share a folder or fill a disk (io/output_lock.h, io/csv_log.h), as a new user would
// meet them: a second `pmvs run --out X` while one runs into X is refused and the first run's log
// stays its own; a run on a full 300 KB tmpfs stops with one error line and a log of whole rows.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "test_support.h"

namespace pmvs {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

// The default scenario at 160x120 with a gain so small, and the stop rules that would end a slow
// run (settle, no_progress, growth) off, that it runs until stopped.
std::vector<std::string> EndlessRun(const std::string& dir) {
  return {"run",
          "--out",
          dir,
          "--quiet",
          "--no-frames",
          "--set",
          "camera.width=160",
          "--set",
          "camera.height=120",
          "--set",
          "servo.moments.gain=0.001",
          "--set",
          "servo.max_iterations=100000000",
          "--set",
          "servo.stop.settle_frames=0",
          "--set",
          "servo.stop.no_progress_frames=0",
          "--set",
          "servo.stop.growth_frames=0"};
}

pid_t Spawn(const std::vector<std::string>& args, const std::string& log_path) {
  const pid_t pid = fork();
  if (pid == 0) {
    const int fd = open(log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, 1);
    dup2(fd, 2);
    const std::string exe = test::PmvsBinary();
    std::vector<char*> argv{const_cast<char*>(exe.c_str())};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(exe.c_str(), argv.data());
    _exit(127);
  }
  return pid;
}

bool WaitRows(const std::string& path, int rows, std::chrono::seconds limit) {
  const auto until = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < until) {
    const std::string t = test::Slurp(path);
    if (std::count(t.begin(), t.end(), '\n') > rows) return true;
    std::this_thread::sleep_for(20ms);
  }
  return false;
}

// The "iteration" column (the first) of a log.csv.
std::vector<int> Iterations(const std::string& path) {
  std::istringstream in(test::Slurp(path));
  std::string line;
  std::getline(in, line);
  std::vector<int> it;
  while (std::getline(in, line)) it.push_back(std::stoi(line.substr(0, line.find(','))));
  return it;
}

TEST(SharedOutputFolder, SecondRunIsRefusedAndTheFirstLogStaysItsOwn) {
  const std::string dir = test::ScratchDir("busy_run");
  const pid_t first = Spawn(EndlessRun(dir), dir + ".first.txt");
  ASSERT_TRUE(WaitRows(dir + "/log.csv", 2, 60s)) << test::Slurp(dir + ".first.txt");
  kill(first, SIGSTOP);  // holds the folder, and cannot finish meanwhile
  const int rc = test::RunPmvs(
      {"run", "--out", dir, "--quiet", "--no-frames", "--set", "servo.max_iterations=2"}, {},
      dir + ".second.txt", dir + ".second.err");
  const std::string err = test::Slurp(dir + ".second.err");
  EXPECT_EQ(rc, 2) << err;
  EXPECT_EQ(err, "pmvs: error: " + dir + ": output folder is in use by another pmvs process (pid " +
                     std::to_string(first) + "); wait for it to finish or choose another --out\n");
  kill(first, SIGCONT);
  kill(first, SIGTERM);
  int status = 0;
  waitpid(first, &status, 0);
  ASSERT_TRUE(WIFEXITED(status)) << "the first run was killed by signal " << WTERMSIG(status);
  const nlohmann::json s = nlohmann::json::parse(test::Slurp(dir + "/summary.json"));
  EXPECT_EQ(s["status"], "interrupted");
  const int rows = test::ExpectCompleteCsv(dir + "/log.csv");
  const std::vector<int> it = Iterations(dir + "/log.csv");
  ASSERT_EQ(static_cast<int>(it.size()), rows);
  for (int i = 0; i < rows; ++i) ASSERT_EQ(it[i], i) << "rows of two runs in one log.csv";

  // The lock left with the first run: the folder takes a new one (--force: it replaces the
  // first run's outputs).
  EXPECT_LE(test::RunPmvs(
                {"run", "--out", dir, "--quiet", "--no-frames", "--force", "--set",
                 "servo.max_iterations=3",
                 "--set", "camera.width=160", "--set", "camera.height=120"},
                {}, dir + ".third.txt", dir + ".third.txt"),
            1)
      << test::Slurp(dir + ".third.txt");
  EXPECT_EQ(Iterations(dir + "/log.csv"), (std::vector<int>{0, 1, 2}));
}

// A run folder holds one run (docs/outputs.md): a second run into a folder with another run's
// frames, images, log and summary is refused and changes nothing; with --force the earlier run's
// files are gone, and the folder holds the new run's log and summary only.
TEST(ReusedRunFolder, IsRefusedAndForceLeavesOnlyTheNewRun) {
  const std::string dir = test::ScratchDir("reused");
  const std::vector<std::string> small = {"--quiet", "--set", "camera.width=80", "--set",
                                          "camera.height=60", "--set", "output.frame_every=1"};
  std::vector<std::string> first = {"run", "--out", dir, "--set", "servo.max_iterations=4"};
  first.insert(first.end(), small.begin(), small.end());
  ASSERT_LE(test::RunPmvs(first, {}, dir + ".1.txt", dir + ".1.txt"), 1)
      << test::Slurp(dir + ".1.txt");
  ASSERT_TRUE(fs::exists(dir + "/frames/frame_00003.png"));
  ASSERT_TRUE(fs::exists(dir + "/final.png"));
  const std::string log_before = test::Slurp(dir + "/log.csv");
  const std::string summary_before = test::Slurp(dir + "/summary.json");

  std::vector<std::string> second = {"run", test::SourcePath("scenarios/paper_b2_6dof.yaml"),
                                     "--out", dir, "--no-frames", "--set",
                                     "servo.max_iterations=2"};
  second.insert(second.end(), small.begin(), small.end());
  EXPECT_EQ(test::RunPmvs(second, {}, dir + ".2.txt", dir + ".2.err"), 2);
  const std::string err = test::Slurp(dir + ".2.err");
  EXPECT_EQ(err.rfind("pmvs: error: " + dir + ": holds the outputs of another run (log.csv, ", 0),
            0u)
      << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_EQ(test::Slurp(dir + "/log.csv"), log_before);
  EXPECT_EQ(test::Slurp(dir + "/summary.json"), summary_before);
  EXPECT_TRUE(fs::exists(dir + "/frames/frame_00003.png"));

  second.push_back("--force");
  ASSERT_LE(test::RunPmvs(second, {}, dir + ".3.txt", dir + ".3.txt"), 1)
      << test::Slurp(dir + ".3.txt");
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(dir)) left.push_back(e.path().filename().string());
  std::sort(left.begin(), left.end());
  EXPECT_EQ(left, (std::vector<std::string>{".pmvs.lock", "log.csv", "summary.json"}));
  const nlohmann::json s = nlohmann::json::parse(test::Slurp(dir + "/summary.json"));
  EXPECT_EQ(s["status"], "max_iterations");
  EXPECT_EQ(s["iterations"].get<int>(), 2);
  EXPECT_EQ(test::ExpectCompleteCsv(dir + "/log.csv"), 2);  // one row per frame
  // output.overwrite: true is --force, from the scenario.
  second.pop_back();
  second.insert(second.end(), {"--set", "output.overwrite=true"});
  EXPECT_LE(test::RunPmvs(second, {}, dir + ".4.txt", dir + ".4.txt"), 1)
      << test::Slurp(dir + ".4.txt");
}

class FullDisk : public ::testing::TestWithParam<bool> {};

TEST_P(FullDisk, RunStopsWithOneLineAndLeavesWholeRows) {
  const bool frames = GetParam();
  const std::string dir = test::ScratchDir("full_disk");
  const std::string why = test::MountPrivateTmpfs(dir, "300k");
  if (!why.empty()) GTEST_SKIP() << "cannot mount a small tmpfs here (" << why << "); run as root";
  std::vector<std::string> args = EndlessRun(dir + "/run");
  if (frames) args.erase(std::find(args.begin(), args.end(), "--no-frames"));
  const std::string log = dir + ".txt";  // outside the tmpfs
  const int rc = test::RunPmvs(args, {}, log + ".out", log);
  const std::string err = test::Slurp(log);
  EXPECT_EQ(rc, 2) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_NE(err.find("No space left on device"), std::string::npos) << err;
  if (!frames) {
    EXPECT_NE(err.find(dir + "/run/log.csv: cannot write log"), std::string::npos) << err;
  }
  EXPECT_GT(test::ExpectCompleteCsv(dir + "/run/log.csv"), 0);
  for (const auto& f : fs::recursive_directory_iterator(dir + "/run")) {
    EXPECT_EQ(f.path().filename().string().find(".tmp."), std::string::npos)
        << "a temporary file was left: " << f.path();
  }
}

INSTANTIATE_TEST_SUITE_P(Frames, FullDisk, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "Frames" : "NoFrames"; });

}  // namespace
}  // namespace pmvs
