// Target material: MuJoCo's specular, shininess and reflectance of the material of geom "target",
// set once in the model, for the desired image and the run alike.
#include "core/error.h"
#include "perturb/perturbation.h"
#include "perturb/perturbed_world.h"
#include "perturb/perturbations.h"
#include "schema/fields.h"

namespace pmvs {

void MaterialFields(FieldVisitor& v, const std::string& name,
                    std::optional<MaterialPerturbation>& material) {
  v.Optional(name, material, [](FieldVisitor& m, MaterialPerturbation& p) {
    m.Double("specular", p.specular, Fraction());
    m.Double("shininess", p.shininess, Fraction());
    m.Double("reflectance", p.reflectance, Fraction());
  });
}

// A model-side setting: applied here, nothing to do during the run.
std::unique_ptr<Perturbation> MakeMaterial(const Perturbations& all, const PerturbationContext&,
                                           PerturbedWorld* w) {
  if (!all.material) return nullptr;
  RequireWorld(w, "material");
  mjModel* m = w->m;
  const MaterialPerturbation& p = *all.material;
  const int g = mj_name2id(m, mjOBJ_GEOM, "target");
  const int mat = g >= 0 ? m->geom_matid[g] : -1;
  if (mat < 0) {
    throw InputError("perturbations.material: the scene has no geom 'target' with a material");
  }
  if (p.specular) m->mat_specular[mat] = static_cast<float>(*p.specular);
  if (p.shininess) m->mat_shininess[mat] = static_cast<float>(*p.shininess);
  if (p.reflectance) m->mat_reflectance[mat] = static_cast<float>(*p.reflectance);
  return nullptr;
}

}  // namespace pmvs
