// The feature registry: one line per feature, PMVS_FEATURE(name, function, is_angle).
// The function is defined in the file named in the comment.
PMVS_FEATURE(xg, FeatureXg, false)        // gravity_center.cc
PMVS_FEATURE(yg, FeatureYg, false)        // gravity_center.cc
PMVS_FEATURE(a, FeatureA, false)          // area.cc
PMVS_FEATURE(xn, FeatureXn, false)        // gravity_center.cc
PMVS_FEATURE(yn, FeatureYn, false)        // gravity_center.cc
PMVS_FEATURE(an, FeatureAn, false)        // area.cc
PMVS_FEATURE(sx, FeatureSx, false)        // c_invariants.cc
PMVS_FEATURE(sy, FeatureSy, false)        // c_invariants.cc
PMVS_FEATURE(px, FeaturePx, false)        // c_invariants.cc
PMVS_FEATURE(py, FeaturePy, false)        // c_invariants.cc
PMVS_FEATURE(alpha, FeatureAlpha, true)   // alpha.cc
