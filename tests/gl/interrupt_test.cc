// SIGINT and SIGTERM during a run and during a campaign (docs/reliability.md): the child pmvs exits
// on its own, a run leaves summary.json with status "interrupted" and a log.csv of complete rows,
// and a campaign leaves a results.csv without a torn row that --resume completes without
// duplicates.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test_support.h"

namespace pmvs {
namespace {

using test::Lines;
using test::WaitLines;

namespace fs = std::filesystem;
using namespace std::chrono_literals;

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

// Waits up to `limit` for the child; kills it (and fails) if it does not exit by itself.
int WaitExit(pid_t pid, std::chrono::seconds limit) {
  const auto until = std::chrono::steady_clock::now() + limit;
  int status = 0;
  while (waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > until) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      ADD_FAILURE() << "pmvs did not exit within " << limit.count() << " s of the signal";
      return -1;
    }
    std::this_thread::sleep_for(20ms);
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

class RunSignal : public ::testing::TestWithParam<int> {};

TEST_P(RunSignal, LeavesInterruptedSummaryAndValidLog) {
  const int sig = GetParam();
  const std::string dir = test::ScratchDir("interrupt_run");
  // Never ends on its own: a tiny tolerance, 100000 frames, and the settle and no-progress rules
  // off (docs/stop_rules.md), so only the signal can stop it.
  const pid_t pid = Spawn({"run", "--quiet", "--no-frames", "--out", dir + "/run", "--set",
                           "camera.width=320", "--set", "camera.height=240", "--set",
                           "servo.max_iterations=100000", "--set", "servo.tolerance=1e-300",
                           "--set", "servo.stop.settle_frames=0", "--set",
                           "servo.stop.no_progress_frames=0"},
                          dir + "/output.txt");
  // The handlers are installed before log.csv is created: wait for a few rows, then ~1 s.
  ASSERT_TRUE(WaitLines(dir + "/run/log.csv", 3, 60s)) << test::Slurp(dir + "/output.txt");
  std::this_thread::sleep_for(1s);
  ASSERT_EQ(kill(pid, sig), 0);
  const int rc = WaitExit(pid, 30s);
  EXPECT_EQ(rc, 1) << test::Slurp(dir + "/output.txt");  // interrupted is not converged: exit 1
  ASSERT_TRUE(fs::exists(dir + "/run/summary.json")) << test::Slurp(dir + "/output.txt");
  const auto s = nlohmann::json::parse(test::Slurp(dir + "/run/summary.json"));
  EXPECT_EQ(s["status"], "interrupted");
  EXPECT_EQ(s["message"], "interrupted by a signal");
  const int rows = test::ExpectCompleteCsv(dir + "/run/log.csv");
  EXPECT_EQ(rows, s["iterations"].get<int>() + 1);
  EXPECT_GT(rows, 3);
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Signals, RunSignal, ::testing::Values(SIGINT, SIGTERM),
                         [](const ::testing::TestParamInfo<int>& i) {
                           return std::string(i.param == SIGINT ? "SIGINT" : "SIGTERM");
                         });

std::set<int> RunIds(const std::string& results) {
  std::set<int> ids;
  std::istringstream in(test::Slurp(results));
  std::string line;
  std::getline(in, line);
  for (; std::getline(in, line);) {
    const int id = std::stoi(line.substr(0, line.find(',')));
    EXPECT_TRUE(ids.insert(id).second) << "run " << id << " twice in " << results;
  }
  return ids;
}

class CampaignSignal : public ::testing::TestWithParam<int> {};

TEST_P(CampaignSignal, NoTornRowAndResumeCompletes) {
  const int sig = GetParam();
  const std::string dir = test::ScratchDir("interrupt_campaign");
  const std::string yaml = dir + "/small.yaml";
  std::ofstream(yaml) << "name: small\n"
                         "base: scenarios/paper_sim_6dof.yaml\n"
                         "set: [texture=textures/natural.png, camera.width=160, camera.height=120]\n"
                         "sampler: {kind: random, shells: 3, per_shell: 2, seed: 7,\n"
                         "          translation_m: [0.005, 0.03], rotation_deg: [1, 5]}\n"
                         "laws: [moments]\n"
                         "max_iterations: 40\n"
                         "success: {translation_mm: 1.0, rotation_deg: 0.1}\n";
  const std::string out = dir + "/out";
  const pid_t pid = Spawn({"campaign", yaml, "--out", out, "--jobs", "2", "--no-plot", "--quiet"},
                          dir + "/output.txt");
  // Signal once the first run has finished (a header and one row), while others are running.
  ASSERT_TRUE(WaitLines(out + "/results.csv", 2, 120s)) << test::Slurp(dir + "/output.txt");
  ASSERT_EQ(kill(pid, sig), 0);
  const int rc = WaitExit(pid, 60s);
  EXPECT_EQ(rc, 1) << test::Slurp(dir + "/output.txt");
  EXPECT_NE(test::Slurp(dir + "/output.txt").find("interrupted; --resume continues it"), std::string::npos);
  const int before = test::ExpectCompleteCsv(out + "/results.csv");
  EXPECT_GE(before, 1);
  const std::set<int> first = RunIds(out + "/results.csv");

  const pid_t again = Spawn({"campaign", yaml, "--out", out, "--jobs", "2", "--no-plot", "--quiet",
                             "--resume"},
                            dir + "/resume.txt");
  const int rc2 = WaitExit(again, 300s);
  EXPECT_TRUE(rc2 == 0 || rc2 == 1) << test::Slurp(dir + "/resume.txt");
  const int after = test::ExpectCompleteCsv(out + "/results.csv");
  EXPECT_EQ(after, 6) << test::Slurp(dir + "/resume.txt");
  const std::set<int> all = RunIds(out + "/results.csv");
  EXPECT_EQ(all.size(), 6u);
  for (int id : first) EXPECT_TRUE(all.count(id)) << "run " << id << " lost by --resume";
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Signals, CampaignSignal, ::testing::Values(SIGINT, SIGTERM),
                         [](const ::testing::TestParamInfo<int>& i) {
                           return std::string(i.param == SIGINT ? "SIGINT" : "SIGTERM");
                         });

// The processes whose command line names `needle` (the campaign's own scratch folder).
std::vector<pid_t> ProcessesNaming(const std::string& needle) {
  std::vector<pid_t> pids;
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::string cmd = test::Slurp(e.path().string() + "/cmdline");
    for (char& c : cmd) c = c == '\0' ? ' ' : c;
    // A zombie has an empty command line: it runs nothing.
    if (cmd.find(needle) != std::string::npos) pids.push_back(std::stoi(name));
  }
  return pids;
}

// The rows of results.csv without their last cell, wall_s (the same result: campaign_results.h).
std::vector<std::string> RowsWithoutWallTime(const std::string& results) {
  std::istringstream in(test::Slurp(results));
  std::vector<std::string> rows;
  for (std::string line; std::getline(in, line);) rows.push_back(line.substr(0, line.rfind(',')));
  return rows;
}

// SIGKILL of the campaign itself, while two workers run: the workers die with it (no orphan
// keeps writing into a run folder), and --resume then gives the rows of a campaign that was never
// interrupted, statuses and final errors included (docs/reliability.md, "Campaigns").
TEST(CampaignKilled, WorkersDieWithItAndResumeMatchesAnUninterruptedCampaign) {
  const std::string dir = test::ScratchDir("killed_campaign");
  const std::string yaml = dir + "/small.yaml";
  std::ofstream(yaml) << "name: small\n"
                         "base: scenarios/paper_sim_6dof.yaml\n"
                         "set: [texture=textures/natural.png, camera.width=160, camera.height=120]\n"
                         "sampler: {kind: random, shells: 2, per_shell: 2, seed: 7,\n"
                         "          translation_m: [0.005, 0.03], rotation_deg: [1, 5]}\n"
                         "laws: [moments]\n"
                         "max_iterations: 40\n"
                         "success: {translation_mm: 1.0, rotation_deg: 0.1}\n";
  const std::string out = dir + "/killed";
  const pid_t pid = Spawn({"campaign", yaml, "--out", out, "--jobs", "2", "--no-plot", "--quiet"},
                          dir + "/output.txt");
  // Both workers have started (each opens its run.log before it runs).
  ASSERT_TRUE(WaitLines(out + "/results.csv", 1, 120s)) << test::Slurp(dir + "/output.txt");
  const auto until = std::chrono::steady_clock::now() + 60s;
  while (!(fs::exists(out + "/runs/000000/run.log") && fs::exists(out + "/runs/000001/run.log")) &&
         std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(5ms);
  }
  ASSERT_EQ(kill(pid, SIGKILL), 0);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  std::vector<pid_t> left = ProcessesNaming(out + "/runs/");
  for (int i = 0; i < 200 && !left.empty(); ++i) {  // up to 2 s
    std::this_thread::sleep_for(10ms);
    left = ProcessesNaming(out + "/runs/");
  }
  EXPECT_TRUE(left.empty()) << left.size() << " workers outlived their campaign";
  for (pid_t p : left) kill(p, SIGKILL);

  const pid_t again = Spawn({"campaign", yaml, "--out", out, "--jobs", "2", "--no-plot", "--quiet",
                             "--resume"},
                            dir + "/resume.txt");
  const int rc = WaitExit(again, 300s);
  EXPECT_TRUE(rc == 0 || rc == 1) << test::Slurp(dir + "/resume.txt");
  const pid_t whole = Spawn({"campaign", yaml, "--out", dir + "/whole", "--jobs", "2",
                             "--no-plot", "--quiet"},
                            dir + "/whole.txt");
  const int rc_whole = WaitExit(whole, 300s);
  EXPECT_EQ(rc, rc_whole) << test::Slurp(dir + "/whole.txt");
  const std::vector<std::string> resumed = RowsWithoutWallTime(out + "/results.csv");
  EXPECT_EQ(resumed.size(), 5u) << test::Slurp(out + "/results.csv");  // the header, 4 runs
  EXPECT_EQ(resumed, RowsWithoutWallTime(dir + "/whole/results.csv"));
  // Each run's log is one process's: as many lines as the uninterrupted run's, one final line.
  for (int id = 0; id < 4; ++id) {
    const std::string run = "/runs/00000" + std::to_string(id);
    const std::string log = test::Slurp(out + run + "/run.log");
    EXPECT_EQ(Lines(out + run + "/run.log"), Lines(dir + "/whole" + run + "/run.log")) << log;
    EXPECT_NE(log.find(out + run + "/summary.json"), std::string::npos) << log;
    EXPECT_EQ(log.find("in use"), std::string::npos) << log;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace pmvs
