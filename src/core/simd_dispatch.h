// Which instruction set the SIMD kernels use (moments/moment_kernels.h, core/dark_background.cc; docs/benchmarks.md, "SIMD
// dispatch"). One binary carries every set; the best one this CPU runs is chosen at start-up, or
// the environment variable PMVS_SIMD forces one: scalar, avx2, avx512 (the best AVX-512 set:
// avx512-vnni, else avx512-bw), avx512-bw or avx512-vnni. All sets give bit-identical moments.
#pragma once
#include <string>
#include <vector>

namespace pmvs {

enum class SimdPath { kScalar, kAvx2, kAvx512Bw, kAvx512Vnni };

// "scalar", "avx2", "avx512-bw", "avx512-vnni".
const char* SimdPathName(SimdPath path);
// The sets built into this binary that this CPU can run, scalar first.
std::vector<SimdPath> SupportedSimdPaths();
// The set in use: PMVS_SIMD's, else the last of SupportedSimdPaths(). Decided at the first call.
// Throws InputError (one line naming PMVS_SIMD and its value) for an unknown value or one this
// CPU cannot run; pmvs calls it before anything else, so that is exit 2 at start-up.
SimdPath ActiveSimdPath();

}  // namespace pmvs
