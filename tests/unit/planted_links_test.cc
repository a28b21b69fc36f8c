// Output paths that cannot be redirected (io/atomic_file.h, docs/reliability.md "Output folders"):
// a symbolic link planted inside an output folder, at a file or folder that `pmvs run`,
// `pmvs campaign` or `pmvs report` writes, is refused with one error line naming it and exit 2,
// and the file or folder it points to is left as it was. Every refusal comes before the first
// frame is rendered, so none of these cases needs GL.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <string>
#include <vector>

#include "core/error.h"
#include "io/atomic_file.h"
#include "io/csv_log.h"
#include "io/output_lock.h"
#include "test_support.h"

namespace pmvs {
namespace {

namespace fs = std::filesystem;

struct LinkCase {
  const char* name;     // the test's name
  const char* command;  // run, campaign or report
  const char* link;     // the path planted as a link, relative to the output folder
  bool folder;          // the link points to a folder (else to a file)
};

std::string Listing(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::recursive_directory_iterator(dir)) names.push_back(e.path().string());
  std::sort(names.begin(), names.end());
  std::string s;
  for (const std::string& n : names) s += n + "\n";
  return s;
}

class PlantedLink : public ::testing::TestWithParam<LinkCase> {};

TEST_P(PlantedLink, IsRefusedAndItsTargetIsUntouched) {
  const LinkCase& c = GetParam();
  const std::string root = test::ScratchDir(std::string("link_") + c.name);
  const std::string out = root + "/out", victim = root + "/victim";
  fs::create_directories(out);
  if (c.folder) {
    fs::create_directories(victim);
    std::ofstream(victim + "/keep.txt") << "the victim's file\n";
  } else {
    std::ofstream(victim) << "the victim's file\n";
  }
  const std::string before = c.folder ? Listing(victim) + test::Slurp(victim + "/keep.txt")
                                      : test::Slurp(victim);
  const std::string link = out + "/" + c.link;
  fs::create_directories(fs::path(link).parent_path());
  fs::create_symlink(victim, link);

  std::vector<std::string> args;
  const std::string cmd = c.command;
  if (cmd == "run") {
    args = {"run", test::SourcePath("tests/bad_inputs/good.yaml"), "--out", out, "--quiet"};
  } else if (cmd == "campaign") {
    args = {"campaign", test::SourcePath("scenarios/campaigns/scaling.yaml"), "--out", out,
            "--quiet"};
  } else {
    std::ofstream(out + "/summary.json") << "{}\n";  // the report's check needs one
    args = {"report", out};
  }
  const int rc = test::RunPmvs(args, {}, root + "/stdout.txt", root + "/stderr.txt");
  const std::string err = test::Slurp(root + "/stderr.txt");
  EXPECT_EQ(rc, 2) << err;
  EXPECT_EQ(err.rfind("pmvs: error: ", 0), 0u) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_NE(err.find(link + ": is a symbolic link"), std::string::npos) << err;
  const std::string after = c.folder ? Listing(victim) + test::Slurp(victim + "/keep.txt")
                                     : test::Slurp(victim);
  EXPECT_EQ(after, before) << "the link's target was changed";
  EXPECT_TRUE(fs::is_symlink(link)) << "the link was replaced";
  // Refused before anything was written: no new log or campaign file beside the link.
  const std::string first = cmd == "run" ? "log.csv" : cmd == "campaign" ? "campaign.json" : "";
  if (!first.empty() && first != c.link) {
    EXPECT_FALSE(fs::exists(fs::symlink_status(out + "/" + first))) << first << " was written";
  }
}

// ctest names each case by its name, not by gtest's byte dump of the struct.
void PrintTo(const LinkCase& c, std::ostream* os) { *os << c.name; }

INSTANTIATE_TEST_SUITE_P(
    Outputs, PlantedLink,
    ::testing::Values(LinkCase{"RunLock", "run", ".pmvs.lock", false},
                      LinkCase{"RunLog", "run", "log.csv", false},
                      LinkCase{"RunSummary", "run", "summary.json", false},
                      LinkCase{"RunDesiredPng", "run", "desired.png", false},
                      LinkCase{"RunFramePng", "run", "frames/frame_00000.png", false},
                      LinkCase{"RunFramesFolder", "run", "frames", true},
                      LinkCase{"RunReportFolder", "run", "report", true},
                      LinkCase{"CampaignLock", "campaign", ".pmvs.lock", false},
                      LinkCase{"CampaignResults", "campaign", "results.csv", false},
                      LinkCase{"CampaignMeta", "campaign", "campaign.json", false},
                      LinkCase{"CampaignSummary", "campaign", "summary.json", false},
                      LinkCase{"CampaignRunsFolder", "campaign", "runs", true},
                      LinkCase{"ReportFolder", "report", "report", true},
                      LinkCase{"ReportHtml", "report", "report/report.html", false}),
    [](const auto& info) { return std::string(info.param.name); });

// The same refusals in the library: the lock, a log and an atomic write, each at a link.
TEST(PlantedLinkLibrary, LockLogAndAtomicWriteRefuseALink) {
  const std::string dir = test::ScratchDir("link_lib");
  const std::string victim = dir + "/victim.txt";
  std::ofstream(victim) << "keep\n";
  fs::create_directories(dir + "/out");
  for (const char* name : {".pmvs.lock", "log.csv", "summary.json"}) {
    fs::create_symlink(victim, dir + "/out/" + name);
  }
  EXPECT_THROW(OutputLock lock(dir + "/out"), InputError);
  EXPECT_THROW(CsvLog log(dir + "/out/log.csv", {{"iteration"}}), InputError);
  EXPECT_THROW(WriteFileAtomic(dir + "/out/summary.json", "{}\n"), InputError);
  EXPECT_EQ(test::Slurp(victim), "keep\n");
}

// A second hard link to another file, or a FIFO, at a log's path is refused too: opening it
// would truncate the other file, or wait for a reader.
TEST(PlantedLinkLibrary, HardLinkAndFifoAreRefused) {
  const std::string dir = test::ScratchDir("link_hard");
  const std::string victim = dir + "/victim.txt";
  std::ofstream(victim) << "keep\n";
  fs::create_hard_link(victim, dir + "/log.csv");
  EXPECT_THROW(CsvLog log(dir + "/log.csv", {{"iteration"}}), InputError);
  EXPECT_EQ(test::Slurp(victim), "keep\n");
  ASSERT_EQ(mkfifo((dir + "/fifo.csv").c_str(), 0644), 0);
  EXPECT_THROW(CsvLog log(dir + "/fifo.csv", {{"iteration"}}), InputError);
  // A plain file left by an earlier run is fine, and emptied.
  std::ofstream(dir + "/old.csv") << "old\nrows\n";
  {
    CsvLog log(dir + "/old.csv", {{"iteration"}});
    log.Add(0).EndRow();
  }
  EXPECT_EQ(test::Slurp(dir + "/old.csv"), "iteration\n0\n");
}

}  // namespace
}  // namespace pmvs
