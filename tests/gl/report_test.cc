// pmvs report (docs/report.md): a short run with --video, `pmvs report`, the files it writes, and
// report.html opened in headless Chromium to check that every image loaded. Skips only when
// Chromium is not installed. Labels "gl;report".
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <regex>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "test_support.h"

namespace fs = std::filesystem;

namespace pmvs::test {
namespace {

struct Result {
  int rc = -1;
  std::string out;  // stdout and stderr
};

Result Sh(const std::string& cmd) {
  Result r;
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  if (p == nullptr) return r;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int st = pclose(p);
  r.rc = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

std::string Chromium() {
  for (const char* c : {"chromium", "chromium-browser", "google-chrome"}) {
    if (Sh(std::string("command -v ") + c + " >/dev/null").rc == 0) return c;
  }
  return "";
}

// The DOM of `html` after load, by headless Chromium (no network, throwaway profile).
Result DumpDom(const std::string& chromium, const std::string& html, const std::string& scratch) {
  const std::string profile = scratch + "/chromium-profile";
  fs::create_directories(profile);
  return Sh("timeout 120 " + chromium +
            " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run"
            " --disable-background-networking --disable-component-update --disable-sync"
            " --disable-dev-shm-usage --user-data-dir=" + profile +
            " --virtual-time-budget=10000 --dump-dom 'file://" + html + "' 2>/dev/null");
}

// data-broken of #image-check, written by the page's script on load; -1 when absent.
int BrokenImages(const std::string& dom, int* images) {
  std::smatch tag, b, n;
  if (!std::regex_search(dom, tag, std::regex("<p id=\"image-check\"[^>]*>"))) return -1;
  const std::string t = tag.str();
  if (!std::regex_search(t, b, std::regex("data-broken=\"(\\d+)\"")) ||
      !std::regex_search(t, n, std::regex("data-images=\"(\\d+)\"")))
    return -1;
  *images = std::stoi(n[1]);
  return std::stoi(b[1]);
}

std::string Pmvs() { return "'" + PmvsBinary() + "'"; }

TEST(ReportCommand, MissingRunDirOrSummaryIsAUsageError) {
  const std::string dir = ScratchDir("report_missing");
  Result r = Sh(Pmvs() + " report " + dir + "/nope");
  EXPECT_EQ(r.rc, 2) << r.out;
  EXPECT_NE(r.out.find(dir + "/nope"), std::string::npos) << r.out;
  r = Sh(Pmvs() + " report " + dir);
  EXPECT_EQ(r.rc, 2) << r.out;
  EXPECT_NE(r.out.find(dir + "/summary.json"), std::string::npos) << r.out;
}

TEST(ReportCommand, ShortRunReportLoadsInChromium) {
  const std::string dir = ScratchDir("report_run");
  const std::string run = dir + "/run";
  Result r = Sh(Pmvs() + " run --quiet --video --out " + run +
                " --set servo.max_iterations=60 --set output.frame_every=10"
                " --set camera.width=320 --set camera.height=240");
  ASSERT_TRUE(r.rc == 0 || r.rc == 1) << r.out;  // max_iterations is a status, not a failure
  ASSERT_TRUE(fs::exists(run + "/summary.json")) << r.out;
  EXPECT_TRUE(fs::exists(run + "/frames/overview_00000.png"));
  EXPECT_TRUE(fs::exists(run + "/frames/overview_00050.png"));

  // The report writes nothing outside its folder (matplotlib's cache and config included), and
  // leaves no temporary folder in it: HOME is a fresh, read-only folder without XDG overrides.
  const std::string home = dir + "/home";
  fs::create_directories(home);
  fs::permissions(home, fs::perms::owner_read | fs::perms::owner_exec);
  r = Sh("env -u MPLCONFIGDIR -u XDG_CACHE_HOME -u XDG_CONFIG_HOME HOME=" + home + " " + Pmvs() +
         " report " + run);
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_TRUE(fs::is_empty(home)) << "pmvs report wrote into HOME";
  for (const auto& e : fs::directory_iterator(run)) {
    EXPECT_EQ(e.path().filename().string().rfind(".pmvs-script-", 0), std::string::npos)
        << e.path() << " was left";
  }
  const std::string rep = run + "/report";
  for (const char* f :
       {"fig2a_initial", "fig2b_desired", "fig2c_feature_errors", "fig2d_velocity", "fig2e_pose",
        "fig2f_trajectory", "fig2"}) {
    for (const char* ext : {".png", ".pdf"}) {
      const std::string p = rep + "/" + f + ext;
      ASSERT_TRUE(fs::exists(p)) << p;
      EXPECT_GT(fs::file_size(p), 1000u) << p;
    }
  }
  for (const char* f : {"montage.png", "run.mp4", "report.html"}) {
    const std::string p = rep + "/" + f;
    ASSERT_TRUE(fs::exists(p)) << p;
    EXPECT_GT(fs::file_size(p), 1000u) << p;
  }
  std::stringstream html;
  html << std::ifstream(rep + "/report.html").rdbuf();
  EXPECT_NE(html.str().find("<video src='run.mp4'"), std::string::npos);
  EXPECT_NE(html.str().find("max_iterations"), std::string::npos);

  const std::string chromium = Chromium();
  if (chromium.empty()) GTEST_SKIP() << "chromium is not installed (scripts/setup-deps)";
  r = DumpDom(chromium, rep + "/report.html", dir);
  int images = 0;
  const int broken = BrokenImages(r.out, &images);
  EXPECT_EQ(broken, 0) << "chromium rc " << r.rc << "\n" << r.out.substr(0, 2000);
  EXPECT_GE(images, 8);  // fig2, six panels, montage

  // The check itself: the same page with one missing image must report it.
  std::string bad = html.str();
  bad.insert(bad.find("<h2>Summary</h2>"), "<img src='no_such_image.png'>");
  std::ofstream(rep + "/broken.html") << bad;
  r = DumpDom(chromium, rep + "/broken.html", dir);
  EXPECT_EQ(BrokenImages(r.out, &images), 1) << r.out.substr(0, 2000);
}

}  // namespace
}  // namespace pmvs::test
