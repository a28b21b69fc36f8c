// The start-up choice of the SIMD kernels (simd_dispatch.h). The CPU is asked with
// __builtin_cpu_supports, which also checks that the OS saves the AVX / AVX-512 registers.
#include "core/simd_dispatch.h"

#include <cstdlib>
#include <string>

#include "core/error.h"

namespace pmvs {
namespace {

bool CpuRuns(SimdPath path) {
#if defined(PMVS_X86_KERNELS)
  __builtin_cpu_init();
  const bool avx2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  const bool avx512 =
      avx2 && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw");
  switch (path) {
    case SimdPath::kScalar: return true;
    case SimdPath::kAvx2: return avx2;
    case SimdPath::kAvx512Bw: return avx512;
    case SimdPath::kAvx512Vnni: return avx512 && __builtin_cpu_supports("avx512vnni");
  }
  return false;
#else
  return path == SimdPath::kScalar;
#endif
}

constexpr SimdPath kAllPaths[] = {SimdPath::kScalar, SimdPath::kAvx2, SimdPath::kAvx512Bw,
                                  SimdPath::kAvx512Vnni};

SimdPath ChoosePath() {
  const std::vector<SimdPath> supported = SupportedSimdPaths();
  const char* env = std::getenv("PMVS_SIMD");
  if (env == nullptr || *env == '\0') return supported.back();
  const std::string want = env;
  std::string names;
  for (SimdPath p : kAllPaths) names += std::string(names.empty() ? "" : ", ") + SimdPathName(p);
  if (want == "avx512") {  // the best AVX-512 set
    for (auto it = supported.rbegin(); it != supported.rend(); ++it) {
      if (*it == SimdPath::kAvx512Vnni || *it == SimdPath::kAvx512Bw) return *it;
    }
    throw InputError("PMVS_SIMD=avx512: this CPU (or this build) has no AVX-512 F/BW");
  }
  for (SimdPath p : kAllPaths) {
    if (want != SimdPathName(p)) continue;
    for (SimdPath s : supported) {
      if (s == p) return p;
    }
    throw InputError("PMVS_SIMD=" + want + ": this CPU (or this build) cannot run it; it runs " +
                     SimdPathName(supported.back()) + " and below");
  }
  throw InputError("PMVS_SIMD=" + want + ": unknown; expected one of " + names + ", avx512");
}

}  // namespace

const char* SimdPathName(SimdPath path) {
  switch (path) {
    case SimdPath::kScalar: return "scalar";
    case SimdPath::kAvx2: return "avx2";
    case SimdPath::kAvx512Bw: return "avx512-bw";
    case SimdPath::kAvx512Vnni: return "avx512-vnni";
  }
  return "unknown";
}

std::vector<SimdPath> SupportedSimdPaths() {
  std::vector<SimdPath> out;
  for (SimdPath p : kAllPaths) {
    if (CpuRuns(p)) out.push_back(p);
  }
  return out;
}

SimdPath ActiveSimdPath() {
  static const SimdPath path = ChoosePath();  // a throw leaves it undecided: the next call retries
  return path;
}

}  // namespace pmvs
