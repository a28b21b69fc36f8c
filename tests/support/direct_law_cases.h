// The direct laws at their reference tunings, which are their defaults (docs/direct_laws.md), as
// `--set` lines on the default scenario: the cases that tests/unit/direct_laws_raycast_test.cc
// (ray-cast loop) and tests/gl/direct_laws_run_test.cc (MuJoCo) run from the paper's 6-DOF pose.
// They are the registry's: every law variant (control/law_variants.h) of a law that a dense
// feature names (features/dense_feature_list.inc), but pure luminance, which from that pose
// crosses the target's plane (docs/results.md): a new family or spread joins by itself.
#pragma once
#include <ostream>
#include <string>
#include <vector>

#include "control/law_variants.h"
#include "features/dense_feature.h"

namespace pmvs::test {

struct DirectLawCase {
  std::string name;
  std::vector<std::string> sets;
  // From the paper's pose at 640 x 480 on the MuJoCo testbed: arrives, or stalls far from the
  // goal as docs/results.md records ("The paper's experiments": dom's Krawtchouk family, with the
  // public implementation's inverted image).
  bool arrives_at_640 = true;
};

// gtest prints a case by its name.
inline void PrintTo(const DirectLawCase& c, std::ostream* os) { *os << c.name; }

inline std::vector<DirectLawCase> DirectLawReferenceCases() {
  std::vector<DirectLawCase> cases;
  for (const LawVariant& v : LawVariants()) {
    bool dense = false;
    for (const DenseFeatureInfo& f : DenseFeatureRegistry()) dense = dense || f.law == v.law;
    if (!dense || v.law == "luminance") continue;
    cases.push_back({v.name, v.sets, v.name != "dom_krawtchouk"});
  }
  return cases;
}

}  // namespace pmvs::test
