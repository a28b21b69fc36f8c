// The law variants: every law of law_list.inc at its defaults, and one variant per other name of
// the key its line names as `variants` (pgm's spread, dom's family), named <law>_<name>
// ("pgm_fixed", "dom_tchebichef"). Campaigns, scripts (`pmvs laws`) and tests take the list of
// laws they compare from here, so a new law or a new name of such a key joins them by itself.
#pragma once
#include <string>
#include <vector>

namespace pmvs {

struct LawVariant {
  std::string name;               // "pgm_fixed"
  std::string law;                // "pgm"
  std::vector<std::string> sets;  // {"servo.law=pgm", "servo.pgm.spread=fixed"}: --set lines
  std::string description;        // the law's, with the variant's key and name
};

// In the order of law_list.inc, each law's default first, then the other names in the key's order.
const std::vector<LawVariant>& LawVariants();
// The variant of that name, or nullptr.
const LawVariant* FindLawVariant(const std::string& name);

}  // namespace pmvs
