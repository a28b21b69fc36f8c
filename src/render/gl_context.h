// Off-screen OpenGL contexts for MuJoCo's renderer: OSMesa (Mesa llvmpipe on the CPU) or EGL
// (Mesa's surfaceless platform, or a GPU through EGL's device platform, e.g. NVIDIA).
// MuJoCo needs a context current on the calling thread before mjr_makeContext and every render.
#pragma once
#include <memory>
#include <string>

namespace pmvs {

enum class GlBackend { kOsmesa, kEgl };

// "osmesa" or "egl". An empty flag means the environment variable PMVS_GL, or else osmesa.
// Anything else throws InputError naming the value and the alternatives.
GlBackend ResolveGlBackend(const std::string& flag);
const char* GlBackendName(GlBackend backend);

class GlContext {
 public:
  virtual ~GlContext() = default;
  // Makes the context current on this thread (cheap when it already is).
  virtual void MakeCurrent() = 0;
  virtual GlBackend backend() const = 0;
  // GL_RENDERER and GL_VERSION, for logs.
  virtual std::string description() const = 0;
  // GL_MAX_TEXTURE_SIZE: the largest width or height of a texture this context uploads (0 when
  // it cannot be read). The context must be current.
  virtual int MaxTextureSize() const = 0;
  // glGetError until it says GL_NO_ERROR: the first error recorded since the last call, or 0.
  // The context must be current.
  virtual unsigned TakeError() = 0;
};

// Creates the context and makes it current. width x height is the size of the default framebuffer
// (MuJoCo renders into its own offscreen FBO, so this only has to be non-zero for OSMesa).
// Sets LP_NUM_THREADS=2 first unless the caller set it: one run renders with two llvmpipe threads
// (render times: docs/testbed.md, "Measured numbers"); campaigns running N workers set 1
// (docs/campaigns.md, "How it runs").
// Throws SetupError naming the alternative backend when this one cannot start.
std::unique_ptr<GlContext> CreateGlContext(GlBackend backend, int width = 64, int height = 64);

// Backend factories, one per file (osmesa_context.cc, egl_context.cc).
std::unique_ptr<GlContext> CreateOsmesaContext(int width, int height);
std::unique_ptr<GlContext> CreateEglContext();

}  // namespace pmvs
