// Renders MuJoCo cameras off screen into images with row 0 at the top (mjr_readPixels returns
// rows bottom-up). One Renderer owns its GL context and MuJoCo's scene/render context; use it on
// one thread.
#pragma once
#include <functional>
#include <memory>
#include <vector>

#include <mujoco/mujoco.h>

#include "core/image.h"
#include "core/intrinsics.h"
#include "render/gl_context.h"

namespace pmvs {

struct RenderOptions {
  int width = 640;
  int height = 480;
  int msaa = 0;  // samples; 0 = off (why off: docs/domain.md, "Aliasing")
  GlBackend backend = GlBackend::kOsmesa;
};

// Pinhole intrinsics of MuJoCo camera `cam` rendered at width x height: fy = (H/2)/tan(fovy/2),
// fx = fy, and the principal point at ((W-1)/2, (H-1)/2) with pixel centres at integer u, v, as
// measured by tests/gl/projection_test.cc (OpenGL's image centre lies on a pixel corner at W/2 in
// window coordinates, i.e. between pixel centres W/2-1 and W/2).
Intrinsics CameraIntrinsics(const mjModel* m, int cam, int width, int height);

class Renderer {
 public:
  // Sets m->vis.global.offwidth/offheight (at least width x height) and offsamples before
  // mjr_makeContext. Throws SetupError if the GL backend cannot start.
  Renderer(mjModel* m, const RenderOptions& options);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  RgbImage RenderRgb(const mjData* d, int camera_id);
  // Luma 0..255 (BT.601, as RgbToGray), row flip and conversion fused in one pass.
  GrayImage RenderGray(const mjData* d, int camera_id);
  // Gray and metric depth from one render.
  void RenderGrayDepth(const mjData* d, int camera_id, GrayImage* gray, DepthImage* depth);

  Intrinsics intrinsics(int camera_id) const {
    return CameraIntrinsics(model_, camera_id, options_.width, options_.height);
  }
  const RenderOptions& options() const { return options_; }
  const GlContext& gl() const { return *gl_; }
  mjvOption& option() { return opt_; }
  // Re-uploads texture texid from m->tex_rgb after it was edited (perturbations.static_occlusion).
  // A GL error in the upload throws SetupError naming the texture.
  void UploadTexture(int texid);

  // Called after mjv_updateScene on every render: may append decorative geoms (markers in tests
  // and videos) to the scene. Pass nullptr to clear.
  using SceneHook = std::function<void(mjvScene*)>;
  void set_scene_hook(SceneHook hook) { hook_ = std::move(hook); }

  // The bare MuJoCo loop, for the benchmark: update scene, render, read pixels bottom-up.
  void RenderRaw(const mjData* d, int camera_id, unsigned char* rgb, float* depth);

 private:
  void UploadChecked(int texid);  // mjr_uploadTexture, then glGetError
  mjModel* model_;
  RenderOptions options_;
  std::unique_ptr<GlContext> gl_;
  mjvScene scn_;
  mjvCamera cam_;
  mjvOption opt_;
  mjrContext con_;
  std::vector<unsigned char> rgb_;
  std::vector<float> depth_;
  SceneHook hook_;
};

}  // namespace pmvs
