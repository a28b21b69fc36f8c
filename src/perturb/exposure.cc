// Exposure: every run image becomes gain I + offset; the desired image is the clean render. A gain
// k scales every moment by k, like a global lighting gain (an converges to a depth of sqrt(k) Z*);
// an offset lifts the black background, which eq. (26)'s constant border then no longer is.
#include "perturb/perturbation.h"
#include "perturb/perturbations.h"
#include "schema/fields.h"

namespace pmvs {
namespace {

class Exposure : public Perturbation {
 public:
  explicit Exposure(const ExposurePerturbation& p) : p_(p) {}
  void ProcessImage(GrayImage* image, int) override {
    *image = *image * static_cast<float>(p_.gain) + static_cast<float>(p_.offset);
  }

 private:
  ExposurePerturbation p_;
};

}  // namespace

void ExposureFields(FieldVisitor& v, const std::string& name, ExposurePerturbation& e) {
  v.Map(name, [&](FieldVisitor& m) {
    m.Double("gain", e.gain, Positive());
    m.Double("offset", e.offset, AnyFinite());
  });
}

std::unique_ptr<Perturbation> MakeExposure(const Perturbations& p, const PerturbationContext&,
                                           PerturbedWorld*) {
  const ExposurePerturbation& e = p.exposure;
  if (e.gain == 1.0 && e.offset == 0.0) return nullptr;  // nothing to do
  return std::make_unique<Exposure>(e);
}

}  // namespace pmvs
