// Shared helpers for the tests: paths into the source tree and a scratch directory.
#pragma once
#include <string>

namespace pmvs::test {

// Absolute path of a file in the source tree, e.g. SourcePath("models/gantry.xml").
std::string SourcePath(const std::string& relative);
// A fresh, empty directory under the system temp dir, unique per call.
std::string ScratchDir(const std::string& tag);
// Path of the built pmvs executable.
std::string PmvsBinary();

}  // namespace pmvs::test
