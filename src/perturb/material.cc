// Target material: MuJoCo's specular, shininess and reflectance of the material of geom "target".
#include "core/error.h"
#include "perturb/perturb_internal.h"

namespace pmvs {

void ApplyMaterial(const MaterialPerturbation& p, mjModel* m) {
  const int g = mj_name2id(m, mjOBJ_GEOM, "target");
  const int mat = g >= 0 ? m->geom_matid[g] : -1;
  if (mat < 0) {
    throw InputError("perturbations.material: the scene has no geom 'target' with a material");
  }
  if (p.specular) m->mat_specular[mat] = static_cast<float>(*p.specular);
  if (p.shininess) m->mat_shininess[mat] = static_cast<float>(*p.shininess);
  if (p.reflectance) m->mat_reflectance[mat] = static_cast<float>(*p.reflectance);
}

}  // namespace pmvs
