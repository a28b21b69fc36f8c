// A closed pipe is not a crash (docs/reliability.md, "Output folders"): `pmvs run ... 2>&1 |
// head -1` and `pmvs campaign ... 2>&1 | head -1`, made here with a pipe whose reader closes it
// after the first line. pmvs ignores SIGPIPE, so the run still ends with its summary.json and a
// whole log.csv, and the campaign still writes every row.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "test_support.h"

namespace pmvs {
namespace {

namespace fs = std::filesystem;

// Runs pmvs with stdout and stderr into one pipe, reads its first line, closes the pipe, and
// returns pmvs's exit code (128 + the signal when a signal ended it) and the line.
int RunIntoHead1(const std::vector<std::string>& args, std::string* first_line) {
  int fds[2];
  if (pipe(fds) != 0) return -1;
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(fds[1], 1);
    dup2(fds[1], 2);
    close(fds[0]);
    close(fds[1]);
    const std::string exe = test::PmvsBinary();
    std::vector<char*> argv{const_cast<char*>(exe.c_str())};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(exe.c_str(), argv.data());
    _exit(127);
  }
  close(fds[1]);
  char c;
  while (read(fds[0], &c, 1) == 1 && c != '\n') *first_line += c;
  close(fds[0]);  // as head -1 does: every later write of pmvs meets a closed pipe
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

TEST(ClosedPipe, RunCompletesWithItsSummaryAndWholeLog) {
  const std::string dir = test::ScratchDir("pipe_run");
  std::string line;
  // Progress every frame (not a terminal: one line per frame), so most writes meet the closed
  // pipe; 200 frames of a run that does not converge at 80x60.
  const std::vector<std::string> run = {
      "run", "--no-frames", "--set", "camera.width=80", "--set", "camera.height=60", "--set",
      "servo.max_iterations=200", "--set", "servo.tolerance=1e-300", "--set",
      "servo.stop.settle_frames=0", "--set", "servo.stop.no_progress_frames=0"};
  std::vector<std::string> piped = run;
  piped.insert(piped.end(), {"--out", dir + "/piped"});
  const int rc = RunIntoHead1(piped, &line);
  EXPECT_EQ(rc, 1) << "first line: " << line;  // max_iterations is not success
  ASSERT_TRUE(fs::exists(dir + "/piped/summary.json")) << "first line: " << line;
  const auto s = nlohmann::json::parse(test::Slurp(dir + "/piped/summary.json"));
  EXPECT_EQ(s["status"], "max_iterations");
  EXPECT_EQ(s["iterations"].get<int>(), 200);
  EXPECT_EQ(test::ExpectCompleteCsv(dir + "/piped/log.csv"), 200);  // one row per frame
  // The same run with nothing closed writes the same log, byte for byte (runs are deterministic).
  std::vector<std::string> plain = run;
  plain.insert(plain.end(), {"--out", dir + "/plain", "--quiet"});
  EXPECT_EQ(test::RunPmvs(plain, {}, dir + "/plain.txt", dir + "/plain.txt"), 1);
  EXPECT_EQ(test::Slurp(dir + "/piped/log.csv"), test::Slurp(dir + "/plain/log.csv"));
}

TEST(ClosedPipe, CampaignFinishesEveryRow) {
  const std::string dir = test::ScratchDir("pipe_campaign");
  const std::string yaml = dir + "/small.yaml";
  std::ofstream(yaml) << "name: small\n"
                         "base: scenarios/paper_sim_6dof.yaml\n"
                         "set: [texture=textures/natural.png, camera.width=80, camera.height=60]\n"
                         "sampler: {kind: random, shells: 2, per_shell: 2, seed: 7,\n"
                         "          translation_m: [0.005, 0.03], rotation_deg: [1, 5]}\n"
                         "laws: [moments]\n"
                         "max_iterations: 20\n"
                         "success: {translation_mm: 1.0, rotation_deg: 0.1}\n";
  std::string line;
  const int rc =
      RunIntoHead1({"campaign", yaml, "--out", dir + "/out", "--jobs", "2", "--no-plot"}, &line);
  EXPECT_TRUE(rc == 0 || rc == 1) << "exit " << rc << ", first line: " << line;
  EXPECT_EQ(test::ExpectCompleteCsv(dir + "/out/results.csv"), 4);
  ASSERT_TRUE(fs::exists(dir + "/out/summary.json"));
  const auto s = nlohmann::json::parse(test::Slurp(dir + "/out/summary.json"));
  EXPECT_EQ(s["runs_done"], 4);
  EXPECT_EQ(s["complete"], true);
  const std::string results = test::Slurp(dir + "/out/results.csv");
  EXPECT_EQ(results.find(",crashed,"), std::string::npos) << results;
}

}  // namespace
}  // namespace pmvs
