// What the environment may do to pmvs, and what pmvs still does (docs/reliability.md, "Hostile
// inputs"): a 50 MB scenario is read to its last line; a second SIGINT changes nothing; the de_DE
// and tr_TR locales write the same files as C (dots in every CSV); a read-only working folder and
// a missing HOME do not stop a run (or a report).
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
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

struct Child {
  std::vector<std::string> args;        // argv; args[0] the program (execvp)
  std::vector<std::string> set, unset;  // NAME=VALUE to set, NAMEs to remove
};

// Starts the child, stdout and stderr into log_path.
pid_t Start(const Child& c, const std::string& log_path) {
  const pid_t pid = fork();
  if (pid == 0) {
    const int fd = open(log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, 1);
    dup2(fd, 2);
    for (const std::string& name : c.unset) unsetenv(name.c_str());
    for (const std::string& e : c.set) putenv(const_cast<char*>(e.c_str()));
    std::vector<char*> argv;
    for (const std::string& a : c.args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execvp(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

int Wait(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

int RunChild(const Child& c, const std::string& log_path) { return Wait(Start(c, log_path)); }

const std::string kPmvs = test::PmvsBinary();

// A short run of the default scenario at 80x60 (40 frames, no frames written).
std::vector<std::string> ShortRun(const std::string& out) {
  return {kPmvs, "run", "--quiet", "--no-frames", "--out", out, "--set", "camera.width=80",
          "--set", "camera.height=60", "--set", "servo.max_iterations=40"};
}

nlohmann::json Summary(const std::string& dir) {
  return nlohmann::json::parse(test::Slurp(dir + "/summary.json"), nullptr, false);
}

// A 50 MB scenario (a valid key, 50 MB of comment lines, then a negative gain on its last line)
// is read to its end: exit 2, one line naming the file and the last line.
TEST(HostileEnvironment, FiftyMegabyteScenarioIsReadToItsLastLine) {
  const std::string dir = test::ScratchDir("huge_scenario");
  const std::string yaml = dir + "/huge.yaml";
  int lines = 0;
  {
    std::ofstream out(yaml);
    out << "camera: {width: 80, height: 60}\n";
    ++lines;
    const std::string comment = "# " + std::string(98, 'x') + "\n";
    for (std::size_t size = 0; size < 50u << 20; size += comment.size()) {
      out << comment;
      ++lines;
    }
    out << "servo: {moments: {gain: -5}}\n";
    ++lines;
  }
  ASSERT_GE(fs::file_size(yaml), 50u << 20);
  const int rc = RunChild({{kPmvs, "run", yaml, "--out", dir + "/out", "--quiet"}, {}, {}}, dir + "/err.txt");
  const std::string err = test::Slurp(dir + "/err.txt");
  EXPECT_EQ(rc, 2) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_NE(err.find("huge.yaml"), std::string::npos) << err;
  EXPECT_NE(err.find("servo.moments.gain"), std::string::npos) << err;
  EXPECT_NE(err.find("line " + std::to_string(lines)), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir + "/out/summary.json"));
}

// Two SIGINTs 50 ms apart (a user pressing Ctrl-C twice): the run still finishes its frame and
// writes summary.json `interrupted` and a whole log; a campaign still exits 1, "--resume
// continues it", each of its workers with the same summary and log.
TEST(HostileEnvironment, DoubleSigintEndsLikeOne) {
  const std::string dir = test::ScratchDir("double_sigint");
  std::vector<std::string> run = ShortRun(dir + "/run");
  run.insert(run.end(), {"--set", "servo.max_iterations=100000", "--set", "servo.tolerance=1e-300",
                         "--set", "servo.stop.settle_frames=0", "--set",
                         "servo.stop.no_progress_frames=0"});
  const pid_t pid = Start({run, {}, {}}, dir + "/run.txt");
  ASSERT_TRUE(WaitLines(dir + "/run/log.csv", 3, 60s)) << test::Slurp(dir + "/run.txt");
  ASSERT_EQ(kill(pid, SIGINT), 0);
  std::this_thread::sleep_for(50ms);
  kill(pid, SIGINT);  // may find it gone already
  EXPECT_EQ(Wait(pid), 1) << test::Slurp(dir + "/run.txt");
  const nlohmann::json s = Summary(dir + "/run");
  ASSERT_TRUE(s.is_object()) << test::Slurp(dir + "/run.txt");
  EXPECT_EQ(s["status"], "interrupted");
  EXPECT_EQ(test::ExpectCompleteCsv(dir + "/run/log.csv"), s["iterations"].get<int>() + 1);

  // A campaign whose runs never end by themselves: the signals stop it.
  const std::string yaml = dir + "/endless.yaml";
  std::ofstream(yaml) << "name: endless\n"
                         "base: scenarios/paper_sim_6dof.yaml\n"
                         "set: [texture=textures/natural.png, camera.width=80, camera.height=60,\n"
                         "      servo.tolerance=1e-300, servo.stop.settle_frames=0,\n"
                         "      servo.stop.no_progress_frames=0]\n"
                         "sampler: {kind: random, shells: 2, per_shell: 2, seed: 7,\n"
                         "          translation_m: [0.005, 0.03], rotation_deg: [1, 5]}\n"
                         "laws: [moments]\n"
                         "max_iterations: 100000\n"
                         "success: {translation_mm: 1.0, rotation_deg: 0.1}\n";
  const std::string out = dir + "/campaign";
  const pid_t campaign =
      Start({{kPmvs, "campaign", yaml, "--out", out, "--jobs", "2", "--no-plot"}, {}, {}},
            dir + "/campaign.txt");
  ASSERT_TRUE(WaitLines(out + "/runs/000000/log.csv", 3, 60s)) << test::Slurp(dir + "/campaign.txt");
  ASSERT_TRUE(WaitLines(out + "/runs/000001/log.csv", 3, 60s)) << test::Slurp(dir + "/campaign.txt");
  ASSERT_EQ(kill(campaign, SIGINT), 0);
  std::this_thread::sleep_for(50ms);
  kill(campaign, SIGINT);
  EXPECT_EQ(Wait(campaign), 1);
  const std::string said = test::Slurp(dir + "/campaign.txt");
  EXPECT_NE(said.find("interrupted; --resume continues it"), std::string::npos) << said;
  EXPECT_EQ(said.find("internal error"), std::string::npos) << said;
  EXPECT_EQ(test::ExpectCompleteCsv(out + "/results.csv"), 0) << "an interrupted run has no row";
  // Each worker finished its frame and wrote its summary, as one SIGINT makes it.
  for (const char* run : {"/runs/000000", "/runs/000001"}) {
    const nlohmann::json w = Summary(out + run);
    ASSERT_TRUE(w.is_object()) << run << ": " << test::Slurp(out + run + "/run.log");
    EXPECT_EQ(w["status"], "interrupted") << run;
    EXPECT_EQ(test::ExpectCompleteCsv(out + run + "/log.csv"), w["iterations"].get<int>() + 1);
  }
  fs::remove_all(dir);
}

// de_DE and tr_TR (compiled with localedef into the test's folder and found through LOCPATH, so
// no locale need be installed): a run and a campaign write byte for byte the log.csv and the
// results.csv rows (wall time aside) they write in the C locale, so dots in every CSV.
TEST(HostileEnvironment, GermanAndTurkishLocalesWriteTheFilesOfTheCLocale) {
  for (const char* l : {"de_DE", "tr_TR"}) {
    if (!fs::exists(std::string("/usr/share/i18n/locales/") + l) ||
        std::system("command -v localedef > /dev/null") != 0) {
      GTEST_SKIP() << "localedef or /usr/share/i18n/locales/" << l
                   << " is missing (Debian package locales)";
    }
  }
  const std::string dir = test::ScratchDir("locales");
  const std::string yaml = dir + "/small.yaml";
  std::ofstream(yaml) << "name: small\n"
                         "base: scenarios/paper_sim_6dof.yaml\n"
                         "set: [texture=textures/natural.png, camera.width=80, camera.height=60]\n"
                         "sampler: {kind: random, shells: 1, per_shell: 2, seed: 7,\n"
                         "          translation_m: [0.005, 0.03], rotation_deg: [1, 5]}\n"
                         "laws: [moments]\n"
                         "max_iterations: 20\n"
                         "success: {translation_mm: 1.0, rotation_deg: 0.1}\n";
  const auto rows = [](const std::string& path) {
    std::vector<std::string> out;
    std::istringstream in(test::Slurp(path));
    for (std::string line; std::getline(in, line);) out.push_back(line.substr(0, line.rfind(',')));
    return out;
  };
  const auto run_in = [&](const std::string& name, const std::vector<std::string>& env) {
    const std::string out = dir + "/" + name;
    EXPECT_LE(RunChild({ShortRun(out + "_run"), env, {"LANG", "LANGUAGE"}}, out + "_run.txt"), 1)
        << test::Slurp(out + "_run.txt");
    EXPECT_LE(RunChild({{kPmvs, "campaign", yaml, "--out", out + "_campaign", "--jobs", "2",
                    "--no-plot", "--quiet"},
                   env,
                   {"LANG", "LANGUAGE"}},
                  out + "_campaign.txt"),
              1)
        << test::Slurp(out + "_campaign.txt");
  };
  run_in("C", {"LC_ALL=C"});
  const std::string c_log = test::Slurp(dir + "/C_run/log.csv");
  ASSERT_GT(Lines(dir + "/C_run/log.csv"), 2);
  ASSERT_NE(c_log.find('.'), std::string::npos);
  const std::string locpath = dir + "/locales";
  for (const std::string l : {"de_DE", "tr_TR"}) {
    const std::string name = l + ".UTF-8";
    const std::string localedef =
        "localedef -i " + l + " -f UTF-8 " + locpath + "/" + name + " > /dev/null 2>&1";
    fs::create_directories(locpath);
    // Exit 1: compiled, with warnings about the source.
    const int made = std::system(localedef.c_str());
    ASSERT_TRUE(made == 0 || made == 1 << 8) << localedef << ": " << made;
    const std::vector<std::string> env = {"LOCPATH=" + locpath, "LC_ALL=" + name};
    // The locale is in force: its decimal point is a comma.
    ASSERT_EQ(RunChild({{"locale", "decimal_point"}, env, {}}, dir + "/" + l + "_point.txt"), 0);
    ASSERT_EQ(test::Slurp(dir + "/" + l + "_point.txt"), ",\n") << l;
    run_in(l, env);
    EXPECT_EQ(test::Slurp(dir + "/" + l + "_run/log.csv"), c_log) << l;
    EXPECT_EQ(Summary(dir + "/" + l + "_run")["final_feature_error_norm"],
              Summary(dir + "/C_run")["final_feature_error_norm"])
        << l;
    EXPECT_EQ(rows(dir + "/" + l + "_campaign/results.csv"), rows(dir + "/C_campaign/results.csv"))
        << l;
  }
  fs::remove_all(dir);
}

// A working folder pmvs cannot write (a read-only tmpfs, in a mount namespace of the child's own:
// root ignores file modes) does not matter: the run writes only into --out.
TEST(HostileEnvironment, ReadOnlyWorkingFolderDoesNotStopARun) {
  if (std::system("unshare --mount --propagation private true 2> /dev/null") != 0) {
    GTEST_SKIP() << "no private mount namespace (needs root or CAP_SYS_ADMIN)";
  }
  const std::string dir = test::ScratchDir("readonly_cwd");
  fs::create_directories(dir + "/cwd");
  std::string run;
  for (const std::string& a : ShortRun(dir + "/out")) run += " '" + a + "'";
  const int rc = RunChild({{"unshare", "--mount", "--propagation", "private", "sh", "-c",
                       "mount -t tmpfs -o ro pmvs_readonly " + dir + "/cwd && cd " + dir +
                           "/cwd && ! touch probe 2> /dev/null && exec" + run},
                      {},
                      {}},
                     dir + "/out.txt");
  const std::string said = test::Slurp(dir + "/out.txt");
  EXPECT_LE(rc, 1) << said;
  EXPECT_EQ(said.find("pmvs:"), std::string::npos) << "no error or warning: " << said;
  ASSERT_TRUE(Summary(dir + "/out").is_object()) << said;
  EXPECT_TRUE(fs::is_empty(dir + "/cwd"));
  // The same run as from a writable folder.
  ASSERT_LE(RunChild({ShortRun(dir + "/plain"), {}, {}}, dir + "/plain.txt"), 1);
  EXPECT_EQ(test::Slurp(dir + "/out/log.csv"), test::Slurp(dir + "/plain/log.csv"));
  fs::remove_all(dir);
}

// Without HOME, a run and its report work (matplotlib's folders go inside the run folder).
TEST(HostileEnvironment, MissingHomeDoesNotStopARunOrItsReport) {
  const std::string dir = test::ScratchDir("no_home");
  const std::vector<std::string> unset = {"HOME", "MPLCONFIGDIR", "XDG_CACHE_HOME",
                                          "XDG_CONFIG_HOME"};
  const int rc = RunChild({ShortRun(dir + "/out"), {}, unset}, dir + "/run.txt");
  const std::string said = test::Slurp(dir + "/run.txt");
  EXPECT_LE(rc, 1) << said;
  EXPECT_EQ(said.find("pmvs:"), std::string::npos) << "no error or warning: " << said;
  ASSERT_TRUE(Summary(dir + "/out").is_object()) << said;
  // The same run as with HOME.
  ASSERT_LE(RunChild({ShortRun(dir + "/plain"), {}, {}}, dir + "/plain.txt"), 1);
  EXPECT_EQ(test::Slurp(dir + "/out/log.csv"), test::Slurp(dir + "/plain/log.csv"));
  EXPECT_EQ(RunChild({{kPmvs, "report", dir + "/out"}, {}, unset}, dir + "/report.txt"), 0)
      << test::Slurp(dir + "/report.txt");
  EXPECT_TRUE(fs::exists(dir + "/out/report/report.html")) << test::Slurp(dir + "/report.txt");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace pmvs
