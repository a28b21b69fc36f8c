// Static occlusion: rectangles of the target's texture ("target_tex") painted with a gray level for
// the run, and the original texture for the desired image. The two versions are kept in memory and
// swapped into m->tex_rgb; the caller re-uploads the texture to the GL context when Set() says so.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/error.h"
#include "perturb/perturbation.h"
#include "perturb/perturbed_world.h"
#include "perturb/perturbations.h"
#include "schema/fields.h"

namespace pmvs {
namespace {

// Painted during the run, original in the desired image.
class TexturePainter : public Perturbation {
 public:
  TexturePainter(const std::vector<StaticOcclusion>& rects, const mjModel* m);
  void ApplyTeach(PerturbedWorld* w) override { Upload(Set(w->m, false), w->upload); }
  void ApplyWorld(PerturbedWorld* w, double) override { Upload(Set(w->m, true), w->upload); }

 private:
  // Returns the texture id to re-upload, or -1 when unchanged.
  int Set(mjModel* m, bool painted);
  static void Upload(int texid, const TextureUpload& upload) {
    if (texid >= 0 && upload) upload(texid);
  }
  int texid_ = -1;
  bool painted_ = false;
  std::vector<unsigned char> original_, occluded_;
};

TexturePainter::TexturePainter(const std::vector<StaticOcclusion>& rects, const mjModel* m) {
  if (rects.empty()) return;
  texid_ = mj_name2id(m, mjOBJ_TEXTURE, "target_tex");
  if (texid_ < 0)
    throw InputError("perturbations.static_occlusion: the scene has no texture 'target_tex'");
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

void RectFields(FieldVisitor& v, StaticOcclusion& s) {
  v.Require("rect_uv", "is required: [u0, v0, u1, v1]");
  v.Vector("rect_uv", s.rect_uv, Fraction());
  v.Check(s.rect_uv[2] > s.rect_uv[0] && s.rect_uv[3] > s.rect_uv[1], "rect_uv",
          "must have u0 < u1 and v0 < v1");
  v.Double("gray", s.gray, Range{0, 255, false, false, "must be a number in [0, 255]"});
}

}  // namespace

void StaticOcclusionFields(FieldVisitor& v, const std::string& name,
                           std::vector<StaticOcclusion>& rects) {
  ListRule one_or_many;
  one_or_many.single_map_ok = true;  // one rectangle as a map, or several as a list of maps
  v.ListOf(name, rects, one_or_many,
           [](FieldVisitor& r, StaticOcclusion& rect, std::size_t) { RectFields(r, rect); });
}

std::unique_ptr<Perturbation> MakeStaticOcclusion(const Perturbations& p, const PerturbationContext&,
                                                  PerturbedWorld* w) {
  if (p.static_occlusion.empty() && w == nullptr) return nullptr;
  RequireWorld(w, "static_occlusion");
  return std::make_unique<TexturePainter>(p.static_occlusion, w->m);
}

}  // namespace pmvs
