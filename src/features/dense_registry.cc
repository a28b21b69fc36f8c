#include "features/dense_feature.h"

namespace pmvs {

#define PMVS_DENSE_FEATURE(name, fn, law, description)                                 \
  DenseFeatureValue fn(const GrayImage& I, const Intrinsics& k, const InverseDepth& zi, \
                       const DenseSettings& p);
#include "features/dense_feature_list.inc"
#undef PMVS_DENSE_FEATURE

const std::vector<DenseFeatureInfo>& DenseFeatureRegistry() {
  static const std::vector<DenseFeatureInfo> registry = {
#define PMVS_DENSE_FEATURE(name, fn, law, description) {#name, &fn, law, description},
#include "features/dense_feature_list.inc"
#undef PMVS_DENSE_FEATURE
  };
  return registry;
}

}  // namespace pmvs
