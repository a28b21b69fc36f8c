// OSMesa backend. libOSMesa carries its own complete GL (it does not go through libglvnd), and
// MuJoCo's GL loader resolves the entry points with OSMesaGetProcAddress when an OSMesa context
// is current, so OSMesa and EGL can live in one process (docs/testbed.md).
#include <GL/osmesa.h>

#include <vector>

#include "core/error.h"
#include "render/gl_context.h"

namespace pmvs {
namespace {

class OsmesaContext : public GlContext {
 public:
  OsmesaContext(int width, int height)
      : width_(width), height_(height), buffer_(4 * static_cast<size_t>(width) * height) {
    const int attribs[] = {OSMESA_FORMAT,     OSMESA_RGBA, OSMESA_DEPTH_BITS, 24,
                           OSMESA_STENCIL_BITS, 8,         OSMESA_PROFILE,    OSMESA_COMPAT_PROFILE,
                           0};
    ctx_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (ctx_ == nullptr) ctx_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    if (ctx_ == nullptr) throw SetupError("OSMesa unavailable: OSMesaCreateContext failed; use --gl egl");
    MakeCurrent();
  }
  ~OsmesaContext() override { OSMesaDestroyContext(ctx_); }

  void MakeCurrent() override {
    if (OSMesaGetCurrentContext() == ctx_) return;
    if (!OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_)) {
      throw SetupError("OSMesa unavailable: OSMesaMakeCurrent failed; use --gl egl");
    }
  }
  GlBackend backend() const override { return GlBackend::kOsmesa; }
  std::string description() const override {
    // Through OSMesa's own loader: a plain glGetString could bind to libglvnd's libGL if some
    // other library (OpenCV's highgui) pulled it in first.
    using GetString = const GLubyte* (*)(GLenum);
    auto get = reinterpret_cast<GetString>(OSMesaGetProcAddress("glGetString"));
    const auto* renderer = get ? reinterpret_cast<const char*>(get(GL_RENDERER)) : nullptr;
    const auto* version = get ? reinterpret_cast<const char*>(get(GL_VERSION)) : nullptr;
    return std::string("OSMesa ") + (renderer ? renderer : "?") + ", GL " + (version ? version : "?");
  }
  int MaxTextureSize() const override {
    using GetIntegerv = void (*)(GLenum, GLint*);
    auto get = reinterpret_cast<GetIntegerv>(OSMesaGetProcAddress("glGetIntegerv"));
    GLint size = 0;
    if (get) get(GL_MAX_TEXTURE_SIZE, &size);
    return size;
  }
  unsigned TakeError() override {
    using GetError = GLenum (*)();
    auto get = reinterpret_cast<GetError>(OSMesaGetProcAddress("glGetError"));
    GLenum first = GL_NO_ERROR;
    for (int i = 0; get && i < 64; ++i) {  // at most one flag per error kind; 64 is plenty
      const GLenum e = get();
      if (e == GL_NO_ERROR) break;
      if (first == GL_NO_ERROR) first = e;
    }
    return first;
  }

 private:
  OSMesaContext ctx_ = nullptr;
  int width_, height_;
  std::vector<unsigned char> buffer_;
};

}  // namespace

std::unique_ptr<GlContext> CreateOsmesaContext(int width, int height) {
  return std::make_unique<OsmesaContext>(width, height);
}

}  // namespace pmvs
