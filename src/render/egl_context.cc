// EGL backend without a window system: Mesa's surfaceless platform first (llvmpipe or a DRI GPU),
// then EGL's device platform, which is what NVIDIA's driver offers on headless machines.
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <string>
#include <vector>

#include "core/error.h"
#include "render/gl_context.h"

namespace pmvs {
namespace {

[[noreturn]] void Fail(const std::string& why) {
  throw SetupError("EGL unavailable: " + why + "; use --gl osmesa");
}

bool HasExtension(const char* list, const char* name) {
  if (list == nullptr) return false;
  const std::string all = std::string(" ") + list + " ";
  return all.find(std::string(" ") + name + " ") != std::string::npos;
}

// Tries to initialise a display; returns EGL_NO_DISPLAY (and terminates it) on failure.
EGLDisplay TryInitialize(EGLDisplay dpy) {
  if (dpy == EGL_NO_DISPLAY) return dpy;
  EGLint major = 0, minor = 0;
  if (eglInitialize(dpy, &major, &minor) == EGL_TRUE) return dpy;
  return EGL_NO_DISPLAY;
}

EGLDisplay OpenDisplay(std::string* platform) {
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (get_platform_display == nullptr) Fail("no eglGetPlatformDisplayEXT");
  if (HasExtension(client, "EGL_MESA_platform_surfaceless")) {
    EGLDisplay dpy = TryInitialize(
        get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr));
    if (dpy != EGL_NO_DISPLAY) {
      *platform = "surfaceless";
      return dpy;
    }
  }
  auto query_devices =
      reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  if (query_devices != nullptr && HasExtension(client, "EGL_EXT_platform_device")) {
    EGLDeviceEXT devices[16];
    EGLint count = 0;
    if (query_devices(16, devices, &count) == EGL_TRUE) {
      for (EGLint i = 0; i < count; ++i) {
        EGLDisplay dpy =
            TryInitialize(get_platform_display(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr));
        if (dpy != EGL_NO_DISPLAY) {
          *platform = "device " + std::to_string(i);
          return dpy;
        }
      }
    }
  }
  Fail("neither the surfaceless nor the device platform initialised (client extensions: " +
       std::string(client ? client : "none") + ")");
}

class EglContext : public GlContext {
 public:
  EglContext() {
    dpy_ = OpenDisplay(&platform_);
    const EGLint config_attribs[] = {EGL_RED_SIZE,   8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8,
                                     EGL_ALPHA_SIZE, 8, EGL_DEPTH_SIZE, 24, EGL_STENCIL_SIZE, 8,
                                     EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config;
    EGLint n = 0;
    if (eglChooseConfig(dpy_, config_attribs, &config, 1, &n) != EGL_TRUE || n < 1) {
      // Surfaceless Mesa may expose no configs; EGL_KHR_no_config_context then works.
      config = EGL_NO_CONFIG_KHR;
    }
    if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) Fail("eglBindAPI(EGL_OPENGL_API) failed");
    ctx_ = eglCreateContext(dpy_, config, EGL_NO_CONTEXT, nullptr);
    if (ctx_ == EGL_NO_CONTEXT) {
      eglTerminate(dpy_);
      Fail("eglCreateContext failed on the " + platform_ + " platform");
    }
    MakeCurrent();
  }
  ~EglContext() override {
    if (eglGetCurrentContext() == ctx_) {
      eglMakeCurrent(dpy_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    }
    eglDestroyContext(dpy_, ctx_);
    // No eglTerminate: the display is shared by every context of this platform in the process.
  }

  void MakeCurrent() override {
    if (eglGetCurrentContext() == ctx_) return;
    if (eglMakeCurrent(dpy_, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx_) != EGL_TRUE) {
      Fail("eglMakeCurrent without a surface failed (needs EGL_KHR_surfaceless_context)");
    }
  }
  GlBackend backend() const override { return GlBackend::kEgl; }
  std::string description() const override {
    using GetString = const unsigned char* (*)(unsigned);
    auto get = reinterpret_cast<GetString>(eglGetProcAddress("glGetString"));
    const auto* renderer = get ? reinterpret_cast<const char*>(get(0x1F01)) : nullptr;  // GL_RENDERER
    const auto* version = get ? reinterpret_cast<const char*>(get(0x1F02)) : nullptr;   // GL_VERSION
    return "EGL " + platform_ + " " + (renderer ? renderer : "?") + ", GL " + (version ? version : "?");
  }

 private:
  EGLDisplay dpy_ = EGL_NO_DISPLAY;
  EGLContext ctx_ = EGL_NO_CONTEXT;
  std::string platform_;
};

}  // namespace

std::unique_ptr<GlContext> CreateEglContext() { return std::make_unique<EglContext>(); }

}  // namespace pmvs
