// Static occlusion: rectangles of the target's texture ("target_tex") painted with a gray level for
// the run, and the original texture for the desired image. The two versions are kept in memory and
// swapped into m->tex_rgb; the caller re-uploads the texture to the GL context when Set() says so.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/error.h"
#include "perturb/perturb_internal.h"

namespace pmvs {

TexturePainter::TexturePainter(const std::vector<StaticOcclusion>& rects, const mjModel* m) {
  if (rects.empty()) return;
  texid_ = mj_name2id(m, mjOBJ_TEXTURE, "target_tex");
  if (texid_ < 0) throw InputError("perturbations.static_occlusion: the scene has no texture 'target_tex'");
  const int w = m->tex_width[texid_], h = m->tex_height[texid_];
  const unsigned char* rgb = m->tex_rgb + m->tex_adr[texid_];
  original_.assign(rgb, rgb + 3 * static_cast<size_t>(w) * h);
  occluded_ = original_;
  // Texture row 0 is the PNG's first row (v = 0), column 0 its first column (u = 0).
  for (const StaticOcclusion& r : rects) {
    const int u0 = std::clamp(static_cast<int>(std::lround(r.rect_uv(0) * w)), 0, w);
    const int v0 = std::clamp(static_cast<int>(std::lround(r.rect_uv(1) * h)), 0, h);
    const int u1 = std::clamp(static_cast<int>(std::lround(r.rect_uv(2) * w)), 0, w);
    const int v1 = std::clamp(static_cast<int>(std::lround(r.rect_uv(3) * h)), 0, h);
    const unsigned char g = static_cast<unsigned char>(std::clamp(std::lround(r.gray), 0L, 255L));
    for (int v = v0; v < v1; ++v) {
      std::memset(occluded_.data() + 3 * (static_cast<size_t>(v) * w + u0), g, 3 * (u1 - u0));
    }
  }
}

int TexturePainter::Set(mjModel* m, bool painted) {
  if (texid_ < 0 || painted == painted_) return -1;
  const std::vector<unsigned char>& src = painted ? occluded_ : original_;
  std::memcpy(m->tex_rgb + m->tex_adr[texid_], src.data(), src.size());
  painted_ = painted;
  return texid_;
}

}  // namespace pmvs
