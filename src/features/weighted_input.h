// Features on weighted moments (docs/weighted_moments.md): the same feature functions (xn, yn, an,
// sx, sy, alpha, ...) on jets of the weighted moments m^w_pq (moments/weighted_moments.h). Because
// each weighted moment carries its own interaction row (derived with grad(w)/w, no constant-border
// assumption), every feature computed from these jets is the weighted feature with its L.
#pragma once
#include "features/feature.h"
#include "moments/moments.h"
#include "moments/weighted_moments.h"

namespace pmvs {

// Weighted moments needed for the features' jets: order 3 features + 1 (L) + 4 (the weight).
constexpr int kWeightedFeatureMomentOrder = kFeatureMomentOrder + kWeightExtraOrder;

// mw: weighted moments of order >= kWeightedFeatureMomentOrder, computed with this K. zstar and
// area_star as in MakeFeatureInput (area_star: the desired image's weighted m00). Throws
// MathError when the order is too low or m^w_00 <= 0.
FeatureInput MakeWeightedFeatureInput(const Moments& mw, const Plane& plane, double zstar,
                                      double area_star, double K);

}  // namespace pmvs
