// The dense features' registry (features/dense_feature_list.inc): each entry's law is a
// registered law, names are unique, and each is named in docs/direct_laws.md, the laws' reference.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "control/servo_law.h"
#include "features/dense_feature.h"
#include "test_support.h"

namespace pmvs {
namespace {

TEST(DenseFeatureRegistry, EachFeatureBelongsToARegisteredLawAndIsDocumented) {
  const std::string doc = test::Slurp(std::string(PMVS_TEST_SOURCE_DIR) + "/docs/direct_laws.md");
  std::set<std::string> names;
  ASSERT_FALSE(DenseFeatureRegistry().empty());
  for (const DenseFeatureInfo& f : DenseFeatureRegistry()) {
    EXPECT_TRUE(names.insert(f.name).second) << f.name;
    EXPECT_FALSE(f.description.empty()) << f.name;
    bool law = false;
    for (const ServoLawInfo& l : ServoLawRegistry()) law |= l.name == f.law;
    EXPECT_TRUE(law) << f.name << ": law " << f.law << " is not registered";
    EXPECT_NE(doc.find("`" + f.name + "`"), std::string::npos)
        << f.name << " is not named in docs/direct_laws.md";
  }
}

}  // namespace
}  // namespace pmvs
