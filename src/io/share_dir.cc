#include "io/share_dir.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <vector>

#include "core/error.h"

namespace pmvs {
namespace {

namespace fs = std::filesystem;

// The marker's name is also written by cmake/pmvs_install.cmake.
constexpr const char* kBuildTreeMarker = "pmvs-share-dir";

struct Anchor {
  fs::path folder, to_prefix = "..";
};

Anchor& TheAnchor() {
  static Anchor a;
  return a;
}

// The executable's folder, or the folder SetShareDirAnchor named.
fs::path ExeFolder() {
  if (!TheAnchor().folder.empty()) return TheAnchor().folder;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe.parent_path();
}

fs::path InstalledShare(const fs::path& bin) {
  return (bin / TheAnchor().to_prefix / "share" / "pmvs").lexically_normal();
}

bool IsDir(const fs::path& p) {
  std::error_code ec;
  return !p.empty() && fs::is_directory(p, ec);
}

// The path in the build tree's marker file, or "" when there is no marker.
fs::path FromMarker(const fs::path& bin) {
  std::ifstream in(bin / kBuildTreeMarker);
  std::string line;
  if (!in || !std::getline(in, line)) return {};
  while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
  return line;
}

std::string Find() {
  const char* env = std::getenv("PMVS_SHARE_DIR");
  if (env != nullptr && *env != '\0') return IsDir(env) ? fs::absolute(env).string() : "";
  const fs::path bin = ExeFolder();
  if (bin.empty()) return "";
  const fs::path marked = FromMarker(bin);
  if (!marked.empty()) return IsDir(marked) ? marked.string() : "";
  const fs::path installed = InstalledShare(bin);
  return IsDir(installed) ? installed.string() : "";
}

}  // namespace

void SetShareDirAnchor(const std::string& folder, const std::string& to_prefix) {
  TheAnchor() = {folder, to_prefix};
}

const std::string& ShareDir() {
  static const std::string dir = Find();
  return dir;
}

std::string ShareDirCandidates() {
  const char* env = std::getenv("PMVS_SHARE_DIR");
  if (env != nullptr && *env != '\0') return std::string("$PMVS_SHARE_DIR=") + env;
  const fs::path bin = ExeFolder();
  return "$PMVS_SHARE_DIR, " + (bin / kBuildTreeMarker).string() + " or " +
         InstalledShare(bin).string();
}

std::string ShareFile(const std::string& relative) {
  const std::string& dir = ShareDir();
  if (dir.empty()) {
    throw SetupError("cannot find pmvs's shared files for " + relative + " (looked for " +
                     ShareDirCandidates() + ")");
  }
  const fs::path p = fs::path(dir) / relative;
  std::error_code ec;
  if (!fs::is_regular_file(p, ec))
    throw SetupError("missing file of the pmvs install: " + p.string());
  return p.string();
}

}  // namespace pmvs
