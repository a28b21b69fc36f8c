#include "render/gl_context.h"

#include <cstdlib>

#include "core/error.h"

namespace pmvs {

GlBackend ResolveGlBackend(const std::string& flag) {
  std::string value = flag;
  if (value.empty()) {
    const char* env = std::getenv("PMVS_GL");
    value = env != nullptr && *env != '\0' ? env : "osmesa";
  }
  if (value == "osmesa") return GlBackend::kOsmesa;
  if (value == "egl") return GlBackend::kEgl;
  throw InputError("unknown GL backend '" + value + "' (from " +
                   (flag.empty() ? "PMVS_GL" : "--gl") + "): use osmesa or egl");
}

const char* GlBackendName(GlBackend backend) {
  return backend == GlBackend::kEgl ? "egl" : "osmesa";
}

std::unique_ptr<GlContext> CreateGlContext(GlBackend backend, int width, int height) {
  // Must precede the first context: llvmpipe reads it once when its screen is created.
  setenv("LP_NUM_THREADS", "2", /*overwrite=*/0);
  if (backend == GlBackend::kEgl) return CreateEglContext();
  return CreateOsmesaContext(width, height);
}

}  // namespace pmvs
