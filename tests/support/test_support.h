// Shared helpers for the tests: paths into the source tree and a scratch directory.
#pragma once
#include <chrono>
#include <cstddef>
#include <string>
#include <vector>

namespace pmvs::test {

// Absolute path of a file in the source tree, e.g. SourcePath("models/gantry.xml").
std::string SourcePath(const std::string& relative);
// A fresh, empty directory under the system temp dir, unique per call.
std::string ScratchDir(const std::string& tag);
// Path of the built pmvs executable.
std::string PmvsBinary();
// The whole file ("" when it cannot be read).
std::string Slurp(const std::string& path);
// The number of complete lines of a file, and a wait (20 ms polls, at most `limit`) until
// it has at least `lines` of them: a child's log shows that it is running its loop.
int Lines(const std::string& path);
bool WaitLines(const std::string& path, int lines, std::chrono::seconds limit);
// Runs the pmvs executable with args and extra NAME=VALUE environment entries, stdout and stderr
// to files (the same file when the paths are equal). Returns the exit code, or 128 + the signal.
int RunPmvs(const std::vector<std::string>& args, const std::vector<std::string>& env,
            const std::string& out_path, const std::string& err_path);
// Cells of one CSV line (quoted cells may hold commas).
size_t CsvCellCount(const std::string& line);
// Expects a CSV file with a header, every row of the header's cell count, and a final newline (no
// torn row). Returns the number of data rows.
int ExpectCompleteCsv(const std::string& path);
// Mounts a tmpfs of `size` bytes (e.g. "300k") on the folder `dir`, in a mount namespace of this
// process's own (unshare), so the mount goes away with the process, and the children that it starts
// see it. Returns "" on success, otherwise why not (not root, no CAP_SYS_ADMIN): skip then.
std::string MountPrivateTmpfs(const std::string& dir, const std::string& size);

}  // namespace pmvs::test

#include "core/image.h"

namespace pmvs::test {

// A smooth, asymmetric synthetic texture (values 0..255): a few anisotropic Gaussian blobs of
// different brightness, fading to black well inside the border (the constant-border assumption).
// Smooth enough that warped images have no aliasing, asymmetric enough that alpha, sx and sy are
// well defined.
GrayImage SmoothTexture(int size = 256);

}  // namespace pmvs::test
