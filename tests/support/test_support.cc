#include "test_support.h"

#include <atomic>
#include <filesystem>
#include <string>
#include <unistd.h>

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
