// The engine: one mechanism per line of perturbation_list.inc (perturbation.h), each hook called
// on every mechanism in the list's order.
#include "perturb/perturbation_engine.h"

#include <vector>

#include "perturb/perturbation.h"

#include "core/error.h"

namespace pmvs {

#define PMVS_PERTURBATION(key, Type, fields, make) \
  std::unique_ptr<Perturbation> make(const Perturbations& p, const PerturbationContext& ctx, \
                                     PerturbedWorld* w);
#include "perturb/perturbation_list.inc"
#undef PMVS_PERTURBATION

std::unique_ptr<Perturbation> NoMechanism(const Perturbations&, const PerturbationContext&,
                                          PerturbedWorld*) {
  return nullptr;
}

void RequireWorld(const PerturbedWorld* w, const char* key) {
  if (w == nullptr) {
    throw InputError(std::string("perturbations.") + key +
                     ": acts on the MuJoCo world, which robot.model raycast does not simulate "
                     "(it renders the textured plane alone)");
  }
}

namespace {

class Engine : public PerturbationEngine {
 public:
  Engine(const Perturbations& s, const PerturbationContext& ctx, PerturbedWorld* w) {
    for (PerturbationFactory make : {
#define PMVS_PERTURBATION(key, Type, fields, make) &make,
#include "perturb/perturbation_list.inc"
#undef PMVS_PERTURBATION
         }) {
      if (std::unique_ptr<Perturbation> p = make(s, ctx, w)) parts_.push_back(std::move(p));
    }
  }

  void ApplyTeach(PerturbedWorld* w) override {
    for (auto& p : parts_) p->ApplyTeach(w);
  }
  void ApplyWorld(PerturbedWorld* w, double t) override {
    for (auto& p : parts_) p->ApplyWorld(w, t);
  }
  GrayImage ProcessImage(const GrayImage& rendered, int iteration) override {
    GrayImage image = rendered;
    for (auto& p : parts_) p->ProcessImage(&image, iteration);
    return image;
  }
  void ProcessDepth(DepthImage* depth, int iteration) override {
    for (auto& p : parts_) p->ProcessDepth(depth, iteration);
  }
  void ProcessTaughtDepth(DepthImage* depth) override {
    for (auto& p : parts_) p->ProcessTaughtDepth(depth);
  }
  Intrinsics ControllerIntrinsics(const Intrinsics& truth) const override {
    Intrinsics k = truth;
    for (const auto& p : parts_) p->ControllerIntrinsics(&k);
    return k;
  }
  double ControllerZstar(double truth) const override {
    for (const auto& p : parts_) p->ControllerZstar(&truth);
    return truth;
  }
  Vector6d ControllerTwistToCamera(const Vector6d& v_believed) const override {
    Vector6d v = v_believed;
    for (const auto& p : parts_) p->ControllerTwistToCamera(&v);
    return v;
  }
  Vector6d HoldCommand(const Vector6d& v_camera, int iteration) override {
    Vector6d v = v_camera;
    for (auto& p : parts_) p->HoldCommand(&v, iteration);
    return v;
  }

 private:
  std::vector<std::unique_ptr<Perturbation>> parts_;
};

}  // namespace

std::unique_ptr<PerturbationEngine> MakePerturbationEngine(const Perturbations& p,
                                                           const PerturbationContext& ctx,
                                                           PerturbedWorld* w) {
  return std::make_unique<Engine>(p, ctx, w);
}

}  // namespace pmvs
