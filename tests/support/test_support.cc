#include "test_support.h"

#include <fcntl.h>
#include <sched.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <thread>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

namespace pmvs::test {

std::string SourcePath(const std::string& relative) {
  return std::string(PMVS_TEST_SOURCE_DIR) + "/" + relative;
}

std::string ScratchDir(const std::string& tag) {
  static std::atomic<int> counter{0};
  auto dir = std::filesystem::temp_directory_path() /
             ("pmvs_test_" + tag + "_" + std::to_string(getpid()) + "_" +
              std::to_string(counter++));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

std::string PmvsBinary() { return PMVS_BINARY; }

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

int Lines(const std::string& path) {
  int n = 0;
  for (char c : Slurp(path)) n += c == '\n';
  return n;
}

bool WaitLines(const std::string& path, int lines, std::chrono::seconds limit) {
  const auto until = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < until) {
    if (Lines(path) >= lines) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

int RunPmvs(const std::vector<std::string>& args, const std::vector<std::string>& env,
            const std::string& out_path, const std::string& err_path) {
  const pid_t pid = fork();
  if (pid == 0) {
    const int out = open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = err_path == out_path ? out : open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(out, 1);
    dup2(err, 2);
    for (const std::string& e : env) putenv(const_cast<char*>(e.c_str()));
    const std::string exe = PmvsBinary();
    std::vector<char*> argv{const_cast<char*>(exe.c_str())};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(exe.c_str(), argv.data());
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

std::string MountPrivateTmpfs(const std::string& dir, const std::string& size) {
  if (unshare(CLONE_NEWNS) != 0) return std::string("unshare(CLONE_NEWNS): ") + std::strerror(errno);
  // Private propagation: the tmpfs must not appear in (or outlive us in) the parent namespace.
  if (mount("none", "/", nullptr, MS_REC | MS_PRIVATE, nullptr) != 0) {
    return std::string("mount --make-rprivate /: ") + std::strerror(errno);
  }
  const std::string opts = "size=" + size + ",mode=0755";
  if (mount("tmpfs", dir.c_str(), "tmpfs", 0, opts.c_str()) != 0) {
    return "mount -t tmpfs -o " + opts + " " + dir + ": " + std::strerror(errno);
  }
  return "";
}

size_t CsvCellCount(const std::string& line) {
  size_t n = 1;
  bool quoted = false;
  for (char c : line) {
    if (c == '"') quoted = !quoted;
    if (c == ',' && !quoted) ++n;
  }
  return n;
}

int ExpectCompleteCsv(const std::string& path) {
  const std::string text = Slurp(path);
  EXPECT_FALSE(text.empty()) << path;
  if (text.empty()) return 0;
  EXPECT_EQ(text.back(), '\n') << path << ": the last row is torn";
  std::istringstream in(text);
  std::string header;
  std::getline(in, header);
  const size_t cells = CsvCellCount(header);
  int rows = 0;
  for (std::string line; std::getline(in, line); ++rows) {
    EXPECT_EQ(CsvCellCount(line), cells) << path << " row " << rows << ": " << line;
  }
  return rows;
}

}  // namespace pmvs::test

#include <cmath>

namespace pmvs::test {

GrayImage SmoothTexture(int size) {
  struct Blob { double u, v, su, sv, angle, amp; };
  const Blob blobs[] = {{0.35, 0.40, 0.10, 0.05, 0.4, 200},  {0.62, 0.35, 0.06, 0.09, -0.3, 150},
                        {0.55, 0.65, 0.12, 0.06, 1.1, 230},  {0.30, 0.68, 0.05, 0.05, 0.0, 120},
                        {0.70, 0.60, 0.04, 0.07, 0.7, 180}};
  GrayImage t(size, size);
  for (int v = 0; v < size; ++v) {
    for (int u = 0; u < size; ++u) {
      const double x = (u + 0.5) / size, y = (v + 0.5) / size;
      double val = 0;
      for (const Blob& b : blobs) {
        const double c = std::cos(b.angle), s = std::sin(b.angle);
        const double du = c * (x - b.u) + s * (y - b.v), dv = -s * (x - b.u) + c * (y - b.v);
        val += b.amp * std::exp(-0.5 * (du * du / (b.su * b.su) + dv * dv / (b.sv * b.sv)));
      }
      // A smooth window that is exactly zero in the outer 8 % of the texture.
      auto window = [](double t) {
        const double d = std::min(t, 1 - t);
        if (d < 0.08) return 0.0;
        if (d > 0.2) return 1.0;
        const double s = (d - 0.08) / 0.12;
        return s * s * (3 - 2 * s);
      };
      t(v, u) = static_cast<float>(std::min(255.0, val) * window(x) * window(y));
    }
  }
  return t;
}

}  // namespace pmvs::test
