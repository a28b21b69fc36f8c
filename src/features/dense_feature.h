// Dense features: functions of the image itself rather than of its moments (docs/direct_laws.md).
// Like a moment feature (features/feature.h), a dense feature returns its value s and its
// interaction matrix L together, L for the depth zi (the plane 1/Z = A x + B y + C or a depth
// image, core/inverse_depth.h). They are listed in features/dense_feature_list.inc, one line
// each; the laws of the same name (control/law_list.inc) compute them with their own buffers and
// schedules, and tests/math/direct_features_fd_test.cc walks the list against finite
// differences of renders.
#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/image.h"
#include "core/intrinsics.h"
#include "core/inverse_depth.h"
#include "features/orthogonal_moments.h"

namespace pmvs {

// What a dense feature is computed with; each reads its own fields.
struct DenseSettings {
  int border_px = 10;          // the pixels left out at the image border (every feature)
  double lambda_px = 3.2;      // the Gaussian mixture's spread
  DomFamily family = DomFamily::kHahn;  // the orthogonal moments' family and order
  int order = 6;
  // The orthogonal moments place their parameters from this image (the law: the current and
  // the desired image); null: from the image itself.
  const GrayImage* reference = nullptr;
};

struct DenseFeatureValue {
  Eigen::VectorXd s;
  Eigen::MatrixXd L;  // one row per entry of s (vx vy vz wx wy wz)
};

using DenseFeatureFn = DenseFeatureValue (*)(const GrayImage& I, const Intrinsics& k,
                                             const InverseDepth& zi, const DenseSettings& p);

struct DenseFeatureInfo {
  std::string name;
  DenseFeatureFn fn;
  std::string law;  // the servo.law that servoes on it
  std::string description;
};

// Every dense feature, in the order of dense_feature_list.inc.
const std::vector<DenseFeatureInfo>& DenseFeatureRegistry();

}  // namespace pmvs
