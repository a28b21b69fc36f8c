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
