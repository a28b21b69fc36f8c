// Output that cannot be mixed or torn (io/output_lock.h, io/csv_log.h): a folder held by one
// process is refused to a second `pmvs run` or `pmvs campaign` with one line and exit code 2, the
// lock goes with its holder, and a log on a full disk keeps only whole rows. The runs that render
// are in tests/gl/output_safety_run_test.cc.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "core/error.h"
#include "io/csv_log.h"
#include "io/output_lock.h"
#include "test_support.h"

namespace pmvs {
namespace {

namespace fs = std::filesystem;

// Exactly one line, "pmvs: error: ..." holding `what`.
void ExpectOneErrorLine(const std::string& err, const std::string& what) {
  EXPECT_EQ(err.rfind("pmvs: error: ", 0), 0u) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_NE(err.find(what), std::string::npos) << err;
}

TEST(OutputLock, SecondLockOnTheSameFolderIsRefusedAndNamesTheHolder) {
  const std::string dir = test::ScratchDir("lock");
  auto first = std::make_unique<OutputLock>(dir);
  try {
    OutputLock second(dir);
    FAIL() << "a second lock on " << dir << " was granted";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(dir + ": output folder is in use by another pmvs process (pid " +
                       std::to_string(getpid()) + ")"),
              std::string::npos)
        << msg;
  }
  first.reset();
  EXPECT_NO_THROW(OutputLock again(dir));  // released with its holder
}

TEST(OutputLock, KilledHolderLeavesTheFolderFree) {
  const std::string dir = test::ScratchDir("lock_kill");
  int ready[2];
  ASSERT_EQ(pipe(ready), 0);
  const pid_t pid = fork();
  if (pid == 0) {
    OutputLock lock(dir);
    (void)!write(ready[1], "x", 1);
    pause();  // until SIGKILL: no destructor runs
    _exit(0);
  }
  char c;
  ASSERT_EQ(read(ready[0], &c, 1), 1);
  EXPECT_THROW(OutputLock busy(dir), InputError);
  kill(pid, SIGKILL);
  waitpid(pid, nullptr, 0);
  EXPECT_NO_THROW(OutputLock free_again(dir));
  close(ready[0]);
  close(ready[1]);
}

TEST(OutputLock, RunIntoABusyFolderIsAOneLineErrorAndTouchesNothing) {
  const std::string dir = test::ScratchDir("lock_run");
  const OutputLock held(dir);
  std::ofstream(dir + "/log.csv") << "iteration\n0\n";  // the holder's files
  const std::string out = dir + "/../" + fs::path(dir).filename().string() + ".out";
  const int rc = test::RunPmvs({"run", test::SourcePath("tests/bad_inputs/good.yaml"), "--out", dir,
                                "--quiet", "--no-frames"},
                               {}, out, out + ".err");
  EXPECT_EQ(rc, 2);
  ExpectOneErrorLine(test::Slurp(out + ".err"), "output folder is in use by another pmvs process");
  EXPECT_EQ(test::Slurp(dir + "/log.csv"), "iteration\n0\n");
  EXPECT_FALSE(fs::exists(dir + "/summary.json"));
}

TEST(OutputLock, CampaignIntoABusyFolderIsAOneLineError) {
  const std::string dir = test::ScratchDir("lock_campaign");
  const OutputLock held(dir);
  const std::string out = dir + ".out";
  const int rc = test::RunPmvs(
      {"campaign", test::SourcePath("scenarios/campaigns/scaling.yaml"), "--out", dir, "--quiet"},
      {}, out, out + ".err");
  EXPECT_EQ(rc, 2);
  ExpectOneErrorLine(test::Slurp(out + ".err"), "output folder is in use by another pmvs process");
  EXPECT_FALSE(fs::exists(dir + "/campaign.json"));
  EXPECT_FALSE(fs::exists(dir + "/results.csv"));
}

// 300 KB, as a new user's small quota: rows until the disk is full, then an error naming the file,
// and a file of whole rows (the failed row cut away), whatever the row length.
TEST(CsvLogFullDisk, KeepsOnlyWholeRows) {
  const std::string dir = test::ScratchDir("full_csv");
  const std::string why = test::MountPrivateTmpfs(dir, "300k");
  if (!why.empty()) GTEST_SKIP() << "cannot mount a small tmpfs here (" << why << "); run as root";
  for (int width : {7, 51, 333}) {
    const std::string path = dir + "/log_" + std::to_string(width) + ".csv";
    for (const auto& f : fs::directory_iterator(dir)) fs::remove(f.path());  // the last width's
    CsvLog log(path, {{"iteration"}, {"v", width}});
    Eigen::VectorXd v = Eigen::VectorXd::LinSpaced(width, 1.0 / 3, 1e5 / 7);
    std::string error;
    std::int64_t written = 0;
    try {
      for (; written < 1000000; ++written) log.Add(written).Add(v).EndRow();
    } catch (const InputError& e) {
      error = e.what();
    }
    ASSERT_FALSE(error.empty()) << "the disk never filled";
    EXPECT_NE(error.find(path + ": cannot write log: No space left on device"), std::string::npos)
        << error;
    EXPECT_EQ(log.rows(), written);
    log.Close();
    EXPECT_EQ(test::ExpectCompleteCsv(path), written) << "width " << width;
    EXPECT_GT(written, 0);
  }
}

}  // namespace
}  // namespace pmvs
