#include <cmath>
#include <string>

#include "core/error.h"
#include "features/feature.h"

namespace pmvs {

#define PMVS_FEATURE(name, fn, angle) Jet fn(const FeatureInput&);
#include "features/feature_list.inc"
#undef PMVS_FEATURE

const std::vector<FeatureInfo>& FeatureRegistry() {
  static const std::vector<FeatureInfo> registry = {
#define PMVS_FEATURE(name, fn, angle) {#name, &fn, angle},
#include "features/feature_list.inc"
#undef PMVS_FEATURE
  };
  return registry;
}

std::vector<std::string> FeatureNames() {
  std::vector<std::string> names;
  for (const FeatureInfo& f : FeatureRegistry()) names.push_back(f.name);
  return names;
}

const std::vector<std::string>& PaperFeatureNames() {
  static const std::vector<std::string> names = {"xn", "yn", "an", "sx", "sy", "alpha"};
  return names;
}

const FeatureInfo& FindFeature(const std::string& name) {
  std::string known;
  for (const FeatureInfo& f : FeatureRegistry()) {
    if (f.name == name) return f;
    known += (known.empty() ? "" : ", ") + f.name;
  }
  throw InputError("unknown feature '" + name + "' (known: " + known + ")");
}

FeatureInput MakeFeatureInput(const Moments& m, const Plane& plane, double zstar,
                              double area_star) {
  if (m.order() < kFeatureMomentOrder) {
    throw MathError("features need moments of order " + std::to_string(kFeatureMomentOrder));
  }
  if (!(m(0, 0) > 0)) {
    throw MathError("m00 = " + std::to_string(m(0, 0)) +
                    ": the image has no intensity (target lost or black image)");
  }
  FeatureInput in;
  in.m = ComputeMomentJets(m, plane);
  in.mu = CentredMomentJets(in.m);
  in.zstar = zstar;
  in.area_star = area_star > 0 ? area_star : m(0, 0);
  return in;
}

FeatureVector StackFeatures(const std::vector<std::string>& names, const FeatureInput& in) {
  FeatureVector out;
  out.names = names;
  out.s.resize(names.size());
  out.L.resize(names.size(), 6);
  out.period.assign(names.size(), 0.0);
  for (size_t i = 0; i < names.size(); ++i) {
    const FeatureInfo& info = FindFeature(names[i]);
    const Jet j = info.fn(in);
    out.s(i) = j.v;
    out.L.row(i) = j.L;
    if (info.is_angle) out.period[i] = in.full_turn() ? 2 * M_PI : M_PI;
  }
  return out;
}

Eigen::VectorXd FeatureError(const FeatureVector& s, const FeatureVector& s_star) {
  Eigen::VectorXd e = s.s - s_star.s;
  for (size_t i = 0; i < s.period.size(); ++i) {
    if (s.period[i] > 0) e(i) = std::remainder(e(i), s.period[i]);
  }
  return e;
}

}  // namespace pmvs
