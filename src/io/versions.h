// Versions of pmvs and the libraries it was built with, for summary.json: a result is only
// reproducible with the software that made it.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

namespace pmvs {

// {"pmvs", "mujoco" (runtime mj_versionString), "mujoco_header", "eigen", "libpng", "libjpeg", "yaml_cpp",
//  "nlohmann_json", "compiler", "simd" (the moment kernels in use), "build_type"}.
nlohmann::json SoftwareVersions();
// `pmvs --version`: "pmvs 0.1.0 (moment kernels: avx512-vnni)".
std::string VersionLine();

}  // namespace pmvs
