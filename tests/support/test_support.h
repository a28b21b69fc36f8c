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

#include "core/image.h"

namespace pmvs::test {

// A smooth, asymmetric synthetic texture (values 0..255): a few anisotropic Gaussian blobs of
// different brightness, fading to black well inside the border (the constant-border assumption).
// Smooth enough that warped images have no aliasing, asymmetric enough that alpha, sx and sy are
// well defined.
GrayImage SmoothTexture(int size = 256);

}  // namespace pmvs::test
