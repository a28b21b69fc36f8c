#include "perturb/perturbations.h"

namespace pmvs {

void Fields(FieldVisitor& v, Perturbations& p) {
#define PMVS_PERTURBATION(key, Type, fields, make) fields(v, #key, p.key);
#include "perturb/perturbation_list.inc"
#undef PMVS_PERTURBATION
}

std::vector<std::string> PerturbationNames() {
  return {
#define PMVS_PERTURBATION(key, Type, fields, make) #key,
#include "perturb/perturbation_list.inc"
#undef PMVS_PERTURBATION
  };
}

}  // namespace pmvs
