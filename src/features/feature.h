// Moment-based visual features (section III). A feature is a pure function of the moment jets:
// it returns its value s and its interaction row L together, as one Jet. Features are listed in
// features/feature_list.inc; adding one is one file, one line there and one test.
#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/intrinsics.h"
#include "moments/jet.h"
#include "moments/moment_jets.h"
#include "moments/moments.h"

namespace pmvs {

// Everything a moment feature may read. m and mu hold orders 0..3 as jets.
struct FeatureInput {
  MomentJets m{0};       // raw moments m_pq with L_mpq (eq. 29)
  MomentJets mu{0};      // centred moments mu_pq
  double zstar = 1;      // Z*, the desired depth (eq. 30)
  double area_star = 0;  // a* = m00 of the desired image (eq. 30); 0 means use this image's own
};

// The raw-moment order features need: third-order centred moments (sx, sy, alpha's sign), plus
// one order for the interaction matrices.
constexpr int kFeatureMomentOrder = 4;

// Builds the jets from moments of order >= kFeatureMomentOrder. Throws MathError when m00 <= 0.
FeatureInput MakeFeatureInput(const Moments& m, const Plane& plane, double zstar, double area_star);

using FeatureFn = Jet (*)(const FeatureInput&);

struct FeatureInfo {
  std::string name;
  FeatureFn fn;
  bool is_angle;  // errors are wrapped to [-pi/2, pi/2) (alpha has period pi)
};

// Every registered feature, in the order of feature_list.inc.
const std::vector<FeatureInfo>& FeatureRegistry();
// Throws InputError naming the unknown feature and the known ones.
const FeatureInfo& FindFeature(const std::string& name);
// The registered names, in registry order.
std::vector<std::string> FeatureNames();
// The paper's feature vector s = (xn, yn, an, sx, sy, alpha) (eq. 30): servo.features' default and
// the features `pmvs moments` prints.
const std::vector<std::string>& PaperFeatureNames();

// The stacked features of eq. (30) for any subset: s (k) and L_s (k x 6).
struct FeatureVector {
  std::vector<std::string> names;
  Eigen::VectorXd s;
  Eigen::MatrixXd L;
};
FeatureVector StackFeatures(const std::vector<std::string>& names, const FeatureInput& in);

// s - s*, with angle features wrapped.
Eigen::VectorXd FeatureError(const FeatureVector& s, const FeatureVector& s_star);

}  // namespace pmvs
