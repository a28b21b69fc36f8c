// The bad-input catalogue (tests/bad_inputs/cases.txt, docs/reliability.md): every case runs the
// real pmvs binary and must end with exit code 2, exactly one line on stderr ("pmvs: error: ...")
// that contains the expected text (naming the file, key or value), and no summary.json in the
// output folder. docs/reliability.md, "Errors and statuses".
#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "test_support.h"

namespace pmvs {
namespace {

namespace fs = std::filesystem;

struct Case {
  std::string name, args, expected;
  int line = 0;
};

std::string Trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t\r");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

std::vector<Case> LoadCases() {
  std::vector<Case> cases;
  std::ifstream in(test::SourcePath("tests/bad_inputs/cases.txt"));
  int n = 0;
  for (std::string line; std::getline(in, line);) {
    ++n;
    if (Trim(line).empty() || Trim(line)[0] == '#') continue;
    const auto p1 = line.find('|'), p2 = line.find('|', p1 + 1);
    Case c;
    c.line = n;
    if (p1 == std::string::npos || p2 == std::string::npos) {
      c.name = "malformed_line_" + std::to_string(n);  // fails in the test body
    } else {
      c.name = Trim(line.substr(0, p1));
      c.args = Trim(line.substr(p1 + 1, p2 - p1 - 1));
      c.expected = Trim(line.substr(p2 + 1));
    }
    cases.push_back(c);
  }
  return cases;
}

void ReplaceAll(std::string* s, const std::string& from, const std::string& to) {
  for (size_t at = 0; (at = s->find(from, at)) != std::string::npos; at += to.size())
    s->replace(at, from.size(), to);
}

class BadInput : public ::testing::TestWithParam<Case> {};

TEST_P(BadInput, ExitsTwoWithOneLine) {
  const Case& c = GetParam();
  ASSERT_FALSE(c.args.empty()) << "cases.txt line " << c.line << ": expected name | args | text";
  ASSERT_FALSE(c.expected.empty()) << "cases.txt line " << c.line;
  const std::string scratch = test::ScratchDir("bad_" + c.name);
  const std::string out_dir = scratch + "/out";
  fs::create_directories(out_dir);
  std::string args = c.args;
  ReplaceAll(&args, "@", test::SourcePath("tests/bad_inputs/"));
  ReplaceAll(&args, "$SRC", test::SourcePath(""));
  ReplaceAll(&args, "$OUT", out_dir);
  std::vector<std::string> argv, env;
  std::istringstream words(args);
  for (std::string w; words >> w;) {
    if (argv.empty() && w.rfind("env:", 0) == 0) {
      env.push_back(w.substr(4));
    } else {
      argv.push_back(w);
    }
  }
  const std::string out = scratch + "/stdout.txt", err = scratch + "/stderr.txt";
  const int rc = test::RunPmvs(argv, env, out, err);
  const std::string text = test::Slurp(err);
  SCOPED_TRACE("pmvs " + args + "\nstderr: " + text + "stdout: " + test::Slurp(out).substr(0, 400));
  EXPECT_EQ(rc, 2);
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n');
  EXPECT_EQ(text.find('\n'), text.size() - 1) << "stderr must be exactly one line";
  EXPECT_EQ(text.rfind("pmvs: error: ", 0), 0u);
  EXPECT_NE(text.find(c.expected), std::string::npos) << "expected text: " << c.expected;
  EXPECT_FALSE(fs::exists(out_dir + "/summary.json"));
  fs::remove_all(scratch);
}

// ctest names each case by this (CMake puts the printed parameter in the name), not by gtest's
// byte dump of the struct.
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

INSTANTIATE_TEST_SUITE_P(Catalogue, BadInput, ::testing::ValuesIn(LoadCases()));

TEST(BadInputCatalogue, HasAtLeast25Cases) { EXPECT_GE(LoadCases().size(), 25u); }

// With --force an old summary.json is removed before the run is checked: a failed run never
// leaves a stale one. Without it, the folder holds another run and is refused, that run's
// summary.json left as it was (docs/outputs.md).
TEST(BadInputCatalogue, StaleSummaryIsRemovedOnFailure) {
  const std::string scratch = test::ScratchDir("bad_stale");
  const std::string old = "{\"status\": \"converged\"}\n";
  std::ofstream(scratch + "/summary.json") << old;
  const std::vector<std::string> args = {
      "run", test::SourcePath("tests/bad_inputs/no_camera_scene.yaml"), "--out", scratch, "--quiet"};
  EXPECT_EQ(test::RunPmvs(args, {}, scratch + "/o.txt", scratch + "/e.txt"), 2);
  EXPECT_NE(test::Slurp(scratch + "/e.txt").find(scratch + ": holds the outputs of another run"),
            std::string::npos)
      << test::Slurp(scratch + "/e.txt");
  EXPECT_EQ(test::Slurp(scratch + "/summary.json"), old);
  std::vector<std::string> forced = args;
  forced.push_back("--force");
  EXPECT_EQ(test::RunPmvs(forced, {}, scratch + "/o.txt", scratch + "/e.txt"), 2);
  EXPECT_NE(test::Slurp(scratch + "/e.txt").find("camera"), std::string::npos)
      << test::Slurp(scratch + "/e.txt");
  EXPECT_FALSE(fs::exists(scratch + "/summary.json"));
  fs::remove_all(scratch);
}

// Exactly one line, "pmvs: error: ..." holding `what`, and exit 2.
void ExpectOneErrorLine(int rc, const std::string& err, const std::string& what) {
  EXPECT_EQ(rc, 2) << err;
  EXPECT_EQ(err.rfind("pmvs: error: ", 0), 0u) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_NE(err.find(what), std::string::npos) << err;
}

// A raw newline (or another control character) in an echoed key, value or path is written as an
// escape: the error stays one line (docs/reliability.md, "Exit codes").
TEST(BadInputCatalogue, ControlCharactersInAMessageAreEscaped) {
  const std::string scratch = test::ScratchDir("bad_newline");
  const std::string e = scratch + "/e.txt";
  int rc = test::RunPmvs(
      {"run", "--out", scratch + "/out", "--quiet", "--set", "servo.moments.gain=fa\nst"}, {},
      scratch + "/o.txt", e);
  ExpectOneErrorLine(rc, test::Slurp(e), "servo.moments.gain");
  rc = test::RunPmvs({"run", "--out", scratch + "/out", "--quiet", "--set", "servo.ga\tin=1"}, {},
                     scratch + "/o.txt", e);
  ExpectOneErrorLine(rc, test::Slurp(e), "servo.ga\\tin");
  rc = test::RunPmvs({"run", scratch + "/no\nsuch\x01.yaml", "--out", scratch + "/out", "--quiet"},
                     {}, scratch + "/o.txt", e);
  ExpectOneErrorLine(rc, test::Slurp(e), "no\\nsuch\\x01.yaml: scenario file not found");
  fs::remove_all(scratch);
}

// A folder named summary.json where the run writes its summary: exit 2 naming it, before the
// run (it was an internal error from the filesystem library).
TEST(BadInputCatalogue, SummaryJsonThatIsAFolderIsAnInputError) {
  const std::string scratch = test::ScratchDir("bad_summary_dir");
  fs::create_directories(scratch + "/out/summary.json/inside");
  const int rc = test::RunPmvs({"run", test::SourcePath("tests/bad_inputs/good.yaml"), "--out",
                                scratch + "/out", "--quiet"},
                               {}, scratch + "/o.txt", scratch + "/e.txt");
  ExpectOneErrorLine(rc, test::Slurp(scratch + "/e.txt"),
                     scratch + "/out/summary.json: is a folder");
  EXPECT_TRUE(fs::exists(scratch + "/out/summary.json/inside"));
  EXPECT_FALSE(fs::exists(scratch + "/out/log.csv"));
  fs::remove_all(scratch);
}

// A FIFO (no writer: reading it would wait) and a loop of symbolic links as the texture: exit 2
// with one line at once, no wait.
TEST(BadInputCatalogue, FifoAndLinkLoopTexturesAreRefused) {
  const std::string scratch = test::ScratchDir("bad_texture_files");
  ASSERT_EQ(mkfifo((scratch + "/fifo.png").c_str(), 0644), 0);
  fs::create_symlink(scratch + "/loop_b.png", scratch + "/loop_a.png");
  fs::create_symlink(scratch + "/loop_a.png", scratch + "/loop_b.png");
  for (const char* name : {"fifo.png", "loop_a.png"}) {
    const int rc = test::RunPmvs({"run", test::SourcePath("tests/bad_inputs/good.yaml"), "--out",
                                  scratch + "/out", "--quiet", "--set",
                                  "texture=" + scratch + "/" + name},
                                 {}, scratch + "/o.txt", scratch + "/e.txt");
    ExpectOneErrorLine(rc, test::Slurp(scratch + "/e.txt"), std::string("texture: file not found: ") +
                                                                scratch + "/" + name);
  }
  fs::remove_all(scratch);
}

}  // namespace
}  // namespace pmvs
