#include "io/versions.h"

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <string>

#include "core/simd_dispatch.h"
#include "io/jpeg_decode.h"
#include "io/png_codec.h"

namespace pmvs {
namespace {

// The project's version comes from CMake's project(VERSION) when the build passes it on.
#ifdef PMVS_VERSION
constexpr const char* kPmvsVersion = PMVS_VERSION;
#else
constexpr const char* kPmvsVersion = "0.1.0";
#endif

std::string Compiler() {
#if defined(__clang__)
  return std::string("clang ") + __clang_version__;
#elif defined(__GNUC__)
  return std::string("gcc ") + __VERSION__;
#else
  return "unknown";
#endif
}

std::string Dotted(int a, int b, int c) {
  return std::to_string(a) + "." + std::to_string(b) + "." + std::to_string(c);
}

}  // namespace

std::string VersionLine() {
  return std::string("pmvs ") + kPmvsVersion + " (moment kernels: " +
         SimdPathName(ActiveSimdPath()) + ")";
}

nlohmann::json SoftwareVersions() {
  nlohmann::json j;
  j["pmvs"] = kPmvsVersion;
  j["mujoco"] = mj_versionString();
  j["mujoco_header"] = mjVERSION_HEADER;
  j["eigen"] = Dotted(EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION);
  j["libpng"] = PngLibraryVersion();    // at run time
  j["libjpeg"] = JpegLibraryVersion();  // at build time (libjpeg has no run-time version call)
  // yaml-cpp 0.7's headers carry no version macro; a build may pass one in.
#ifdef PMVS_YAML_CPP_VERSION
  j["yaml_cpp"] = PMVS_YAML_CPP_VERSION;
#else
  j["yaml_cpp"] = "unknown (no version macro in its headers)";
#endif
  j["nlohmann_json"] =
      Dotted(NLOHMANN_JSON_VERSION_MAJOR, NLOHMANN_JSON_VERSION_MINOR, NLOHMANN_JSON_VERSION_PATCH);
  j["compiler"] = Compiler();
  // The moment kernels in use (core/simd_dispatch.h): the same binary picks them per CPU.
  j["simd"] = SimdPathName(ActiveSimdPath());
#ifdef NDEBUG
  j["build_type"] = "release (NDEBUG)";
#else
  j["build_type"] = "debug (assertions on)";
#endif
  return j;
}

}  // namespace pmvs
