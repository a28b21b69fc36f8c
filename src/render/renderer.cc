#include "render/renderer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <optional>

#include "core/error.h"
#include "core/warning_capture.h"

namespace pmvs {

Intrinsics CameraIntrinsics(const mjModel* m, int cam, int width, int height) {
  return PinholeFromFovy(width, height, m->cam_fovy[cam]);
}

namespace {

// MuJoCo 2.2 resolves its GL entry points once per process (a static in mjGladLoadGL), through
// whichever loader it finds first. Entry points from one backend do not drive the other's
// contexts, so a process renders with one backend only.
void BindBackendOnce(GlBackend backend) {
  static std::mutex mutex;
  static std::optional<GlBackend> bound;
  std::lock_guard<std::mutex> lock(mutex);
  if (!bound) {
    bound = backend;
  } else if (*bound != backend) {
    throw SetupError(std::string("this process already renders with ") + GlBackendName(*bound) +
                     " and MuJoCo binds its GL functions once per process; cannot also use " +
                     GlBackendName(backend));
  }
}

std::string TextureName(const mjModel* m, int texid) {
  const char* name = mj_id2name(m, mjOBJ_TEXTURE, texid);
  return name ? name : std::to_string(texid);
}

std::string GlErrorText(unsigned e) {
  const char* name = e == 0x500 ? "GL_INVALID_ENUM"
                     : e == 0x501 ? "GL_INVALID_VALUE"
                     : e == 0x502 ? "GL_INVALID_OPERATION"
                     : e == 0x505 ? "GL_OUT_OF_MEMORY"
                     : e == 0x506 ? "GL_INVALID_FRAMEBUFFER_OPERATION"
                                  : "an OpenGL error";
  char code[16];
  std::snprintf(code, sizeof code, "0x%x", e);
  return std::string(name) + " (" + code + ")";
}

}  // namespace

void Renderer::UploadChecked(int texid) {
  gl_->TakeError();  // what an earlier call left is not this upload's
  mjr_uploadTexture(model_, &con_, texid);
  if (const unsigned e = gl_->TakeError()) {
    const mjModel* m = model_;
    throw SetupError("texture " + TextureName(m, texid) + " (" + std::to_string(m->tex_width[texid]) +
                     "x" + std::to_string(m->tex_height[texid]) + " pixels) did not upload to " +
                     GlBackendName(options_.backend) + ": " + GlErrorText(e));
  }
}

Renderer::Renderer(mjModel* m, const RenderOptions& options) : model_(m), options_(options) {
  if (options.width <= 0 || options.height <= 0) throw InputError("render size must be positive");
  gl_ = CreateGlContext(options.backend);
  BindBackendOnce(options.backend);
  // A texture larger than the GL limit would not upload (GL_INVALID_VALUE, a MuJoCo warning) and
  // render blank: refused before anything is rendered.
  const int limit = gl_->MaxTextureSize();
  for (int i = 0; i < m->ntex && limit > 0; ++i) {
    const int w = m->tex_width[i];
    const int h = m->tex_type[i] == mjTEXTURE_2D ? m->tex_height[i] : w;  // cube: square faces
    if (w > limit || h > limit) {
      throw InputError("texture " + TextureName(m, i) +
                       " is " + std::to_string(w) + "x" + std::to_string(m->tex_height[i]) +
                       " pixels, larger than this GL's limit of " + std::to_string(limit) +
                       " (GL_MAX_TEXTURE_SIZE of " + GlBackendName(options.backend) + ")");
    }
  }
  m->vis.global.offwidth = std::max(m->vis.global.offwidth, options.width);
  m->vis.global.offheight = std::max(m->vis.global.offheight, options.height);
  m->vis.quality.offsamples = options.msaa;
  mjv_defaultScene(&scn_);
  mjv_defaultCamera(&cam_);
  mjv_defaultOption(&opt_);
  mjr_defaultContext(&con_);
  mjv_makeScene(m, &scn_, 2000);
  {
    // mjr_makeContext uploads every texture and reads glGetError itself: an error there is only
    // its warning "OpenGL error ... in or before mjr_makeContext", seen here while pmvs's MuJoCo
    // handlers are installed (robot/mujoco_handlers.h: pmvs's main and the Python module install
    // them). Then each texture is uploaded again, checked, and the one GL refuses is a
    // SetupError naming it (docs/reliability.md).
    const WarningCapture capture;
    gl_->TakeError();
    mjr_makeContext(m, &con_, mjFONTSCALE_100);
    bool gl_error = gl_->TakeError() != 0;
    for (const std::string& w : capture.warnings()) gl_error |= w.rfind("OpenGL error", 0) == 0;
    try {
      for (int i = 0; gl_error && i < m->ntex; ++i) UploadChecked(i);
    } catch (...) {
      mjr_freeContext(&con_);
      mjv_freeScene(&scn_);
      throw;
    }
  }
  if (con_.offFBO == 0) {
    throw SetupError(std::string("MuJoCo could not create its offscreen buffer on ") +
                     GlBackendName(options.backend) + "; use --gl " +
                     (options.backend == GlBackend::kEgl ? "osmesa" : "egl"));
  }
  mjr_setBuffer(mjFB_OFFSCREEN, &con_);
  cam_.type = mjCAMERA_FIXED;
  rgb_.resize(3 * static_cast<size_t>(options.width) * options.height);
  depth_.resize(static_cast<size_t>(options.width) * options.height);
}

Renderer::~Renderer() {
  gl_->MakeCurrent();
  mjr_freeContext(&con_);
  mjv_freeScene(&scn_);
}

void Renderer::UploadTexture(int texid) {
  gl_->MakeCurrent();
  UploadChecked(texid);
}

void Renderer::RenderRaw(const mjData* d, int camera_id, unsigned char* rgb, float* depth) {
  gl_->MakeCurrent();
  cam_.fixedcamid = camera_id;
  const mjrRect viewport = {0, 0, options_.width, options_.height};
  // mjv_updateScene only reads mjData; the C API is not const-correct.
  mjv_updateScene(model_, const_cast<mjData*>(d), &opt_, nullptr, &cam_, mjCAT_ALL, &scn_);
  if (hook_) hook_(&scn_);
  mjr_render(viewport, &scn_, &con_);
  mjr_readPixels(rgb, depth, viewport, &con_);
}

RgbImage Renderer::RenderRgb(const mjData* d, int camera_id) {
  RenderRaw(d, camera_id, rgb_.data(), nullptr);
  const int w = options_.width, h = options_.height;
  RgbImage out;
  out.width = w;
  out.height = h;
  out.data.resize(3 * w * h);
  for (int v = 0; v < h; ++v) {
    std::copy_n(rgb_.data() + 3 * static_cast<size_t>(h - 1 - v) * w, 3 * w, out.pixel(0, v));
  }
  return out;
}

GrayImage Renderer::RenderGray(const mjData* d, int camera_id) {
  GrayImage gray;
  RenderGrayDepth(d, camera_id, &gray, nullptr);
  return gray;
}

void Renderer::RenderGrayDepth(const mjData* d, int camera_id, GrayImage* gray, DepthImage* depth) {
  RenderRaw(d, camera_id, rgb_.data(), depth ? depth_.data() : nullptr);
  const int w = options_.width, h = options_.height;
  gray->resize(h, w);
  for (int v = 0; v < h; ++v) {
    const unsigned char* src = rgb_.data() + 3 * static_cast<size_t>(h - 1 - v) * w;
    float* dst = gray->data() + static_cast<size_t>(v) * w;
    for (int u = 0; u < w; ++u) {
      dst[u] = 0.299f * src[3 * u] + 0.587f * src[3 * u + 1] + 0.114f * src[3 * u + 2];
    }
  }
  if (depth == nullptr) return;
  // OpenGL depth buffer d in [0,1] -> eye depth: z = 2 n f / (f + n - (2 d - 1)(f - n)), written
  // z = n f / (f (1 - d) + n d): 1 - d is exact in float for d >= 1/2, so the far range, where d
  // nears 1, loses nothing to cancellation. d = 1, the cleared far plane, is no return: 0
  // (plant/camera.h, RenderGrayDepth).
  const float n = static_cast<float>(model_->vis.map.znear * model_->stat.extent);
  const float f = static_cast<float>(model_->vis.map.zfar * model_->stat.extent);
  const float nf = n * f;
  depth->resize(h, w);
  for (int v = 0; v < h; ++v) {
    const Eigen::Map<const Eigen::ArrayXf> d(depth_.data() + static_cast<size_t>(h - 1 - v) * w, w);
    // No branch, so that it vectorises: (1 - d) 2^25 >= 2 for every float d < 1, so the factor
    // is exactly 1 there and 0 at d = 1.
    Eigen::Map<Eigen::ArrayXf>(depth->data() + static_cast<size_t>(v) * w, w) =
        nf / (f * (1.0f - d) + n * d) * ((1.0f - d) * 33554432.0f).min(1.0f);
  }
}

}  // namespace pmvs
