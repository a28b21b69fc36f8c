// Versions of pmvs and the libraries it was built with, for summary.json: a result is only
// reproducible with the software that made it.
#pragma once
#include <nlohmann/json.hpp>

namespace pmvs {

// {"pmvs", "mujoco" (runtime mj_versionString), "mujoco_header", "eigen", "opencv", "yaml_cpp",
//  "nlohmann_json", "compiler", "build_type"}.
nlohmann::json SoftwareVersions();

}  // namespace pmvs
