// EGL backend without a window system: Mesa's surfaceless platform first (llvmpipe or a DRI GPU),
// then EGL's device platform, which is what NVIDIA's driver offers on headless machines.
//
// libEGL is opened here with dlopen, never linked: MuJoCo's GL loader looks up eglGetProcAddress
// in the global namespace before OSMesaGetProcAddress, so a linked libEGL would make every OSMesa
// render fail ("gladLoadGL error"). With --as-needed (Debian's default) the -lEGL on the link line
// drops out because nothing references it. Once a context works, the library is promoted to
// RTLD_GLOBAL so that MuJoCo picks EGL's loader (docs/testbed.md, "GL backends").
#define EGL_NO_PROTOTYPES
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <dlfcn.h>

#include <string>

#include "core/error.h"
#include "render/gl_context.h"

namespace pmvs {
namespace {

[[noreturn]] void Fail(const std::string& why) {
  throw SetupError("EGL unavailable: " + why + "; use --gl osmesa");
}

// The EGL entry points, resolved from the dlopen'ed libEGL.
struct Egl {
  PFNEGLGETPROCADDRESSPROC GetProcAddress;
  PFNEGLQUERYSTRINGPROC QueryString;
  PFNEGLINITIALIZEPROC Initialize;
  PFNEGLCHOOSECONFIGPROC ChooseConfig;
  PFNEGLBINDAPIPROC BindAPI;
  PFNEGLCREATECONTEXTPROC CreateContext;
  PFNEGLDESTROYCONTEXTPROC DestroyContext;
  PFNEGLMAKECURRENTPROC MakeCurrent;
  PFNEGLGETCURRENTCONTEXTPROC GetCurrentContext;
  PFNEGLTERMINATEPROC Terminate;
};

const Egl& LoadEgl() {
  static const Egl egl = [] {
    void* lib = dlopen("libEGL.so.1", RTLD_NOW | RTLD_LOCAL);
    if (lib == nullptr) Fail(std::string("cannot load libEGL.so.1 (") + dlerror() + ")");
    auto sym = [lib](const char* name) {
      void* f = dlsym(lib, name);
      if (f == nullptr) Fail(std::string("libEGL.so.1 lacks ") + name);
      return f;
    };
    Egl e;
    e.GetProcAddress = reinterpret_cast<PFNEGLGETPROCADDRESSPROC>(sym("eglGetProcAddress"));
    e.QueryString = reinterpret_cast<PFNEGLQUERYSTRINGPROC>(sym("eglQueryString"));
    e.Initialize = reinterpret_cast<PFNEGLINITIALIZEPROC>(sym("eglInitialize"));
    e.ChooseConfig = reinterpret_cast<PFNEGLCHOOSECONFIGPROC>(sym("eglChooseConfig"));
    e.BindAPI = reinterpret_cast<PFNEGLBINDAPIPROC>(sym("eglBindAPI"));
    e.CreateContext = reinterpret_cast<PFNEGLCREATECONTEXTPROC>(sym("eglCreateContext"));
    e.DestroyContext = reinterpret_cast<PFNEGLDESTROYCONTEXTPROC>(sym("eglDestroyContext"));
    e.MakeCurrent = reinterpret_cast<PFNEGLMAKECURRENTPROC>(sym("eglMakeCurrent"));
    e.GetCurrentContext = reinterpret_cast<PFNEGLGETCURRENTCONTEXTPROC>(sym("eglGetCurrentContext"));
    e.Terminate = reinterpret_cast<PFNEGLTERMINATEPROC>(sym("eglTerminate"));
    return e;
  }();
  return egl;
}

bool HasExtension(const char* list, const char* name) {
  if (list == nullptr) return false;
  const std::string all = std::string(" ") + list + " ";
  return all.find(std::string(" ") + name + " ") != std::string::npos;
}

// Tries to initialise a display; returns EGL_NO_DISPLAY (and terminates it) on failure.
EGLDisplay TryInitialize(EGLDisplay dpy) {
  const Egl& egl = LoadEgl();
  if (dpy == EGL_NO_DISPLAY) return dpy;
  EGLint major = 0, minor = 0;
  if (egl.Initialize(dpy, &major, &minor) == EGL_TRUE) return dpy;
  return EGL_NO_DISPLAY;
}

EGLDisplay OpenDisplay(std::string* platform) {
  const Egl& egl = LoadEgl();
  const char* client = egl.QueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      egl.GetProcAddress("eglGetPlatformDisplayEXT"));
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
      reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(egl.GetProcAddress("eglQueryDevicesEXT"));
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
  EglContext() : egl_(LoadEgl()) {
    dpy_ = OpenDisplay(&platform_);
    const EGLint config_attribs[] = {EGL_RED_SIZE,   8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8,
                                     EGL_ALPHA_SIZE, 8, EGL_DEPTH_SIZE, 24, EGL_STENCIL_SIZE, 8,
                                     EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config;
    EGLint n = 0;
    if (egl_.ChooseConfig(dpy_, config_attribs, &config, 1, &n) != EGL_TRUE || n < 1) {
      // Surfaceless Mesa may expose no configs; EGL_KHR_no_config_context then works.
      config = EGL_NO_CONFIG_KHR;
    }
    if (egl_.BindAPI(EGL_OPENGL_API) != EGL_TRUE) Fail("egl_.BindAPI(EGL_OPENGL_API) failed");
    ctx_ = egl_.CreateContext(dpy_, config, EGL_NO_CONTEXT, nullptr);
    if (ctx_ == EGL_NO_CONTEXT) {
      egl_.Terminate(dpy_);
      Fail("eglCreateContext failed on the " + platform_ + " platform");
    }
    MakeCurrent();
    // Only now that EGL works, let MuJoCo's loader see eglGetProcAddress (see the top of this
    // file); a failed probe leaves the process free to fall back to OSMesa.
    if (dlopen("libEGL.so.1", RTLD_NOW | RTLD_NOLOAD | RTLD_GLOBAL) == nullptr) {
      Fail("cannot promote libEGL.so.1 to the global namespace");
    }
  }
  ~EglContext() override {
    if (egl_.GetCurrentContext() == ctx_) {
      egl_.MakeCurrent(dpy_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    }
    egl_.DestroyContext(dpy_, ctx_);
    // No eglTerminate: the display is shared by every context of this platform in the process.
  }

  void MakeCurrent() override {
    if (egl_.GetCurrentContext() == ctx_) return;
    if (egl_.MakeCurrent(dpy_, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx_) != EGL_TRUE) {
      Fail("eglMakeCurrent without a surface failed (needs EGL_KHR_surfaceless_context)");
    }
  }
  GlBackend backend() const override { return GlBackend::kEgl; }
  std::string description() const override {
    using GetString = const unsigned char* (*)(unsigned);
    auto get = reinterpret_cast<GetString>(egl_.GetProcAddress("glGetString"));
    const auto* renderer = get ? reinterpret_cast<const char*>(get(0x1F01)) : nullptr;  // GL_RENDERER
    const auto* version = get ? reinterpret_cast<const char*>(get(0x1F02)) : nullptr;   // GL_VERSION
    return "EGL " + platform_ + " " + (renderer ? renderer : "?") + ", GL " + (version ? version : "?");
  }
  int MaxTextureSize() const override {
    using GetIntegerv = void (*)(unsigned, int*);
    auto get = reinterpret_cast<GetIntegerv>(egl_.GetProcAddress("glGetIntegerv"));
    int size = 0;
    if (get) get(0x0D33, &size);  // GL_MAX_TEXTURE_SIZE
    return size;
  }
  unsigned TakeError() override {
    using GetError = unsigned (*)();
    auto get = reinterpret_cast<GetError>(egl_.GetProcAddress("glGetError"));
    unsigned first = 0;
    for (int i = 0; get && i < 64; ++i) {  // at most one flag per error kind; 64 is plenty
      const unsigned e = get();
      if (e == 0) break;  // GL_NO_ERROR
      if (first == 0) first = e;
    }
    return first;
  }

 private:
  const Egl& egl_;
  EGLDisplay dpy_ = EGL_NO_DISPLAY;
  EGLContext ctx_ = EGL_NO_CONTEXT;
  std::string platform_;
};

}  // namespace

std::unique_ptr<GlContext> CreateEglContext() { return std::make_unique<EglContext>(); }

}  // namespace pmvs
