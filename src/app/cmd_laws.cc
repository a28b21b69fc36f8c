// pmvs laws: the law variants (control/law_variants.h), one line each: the name, a tab, and the
// --set lines that make it, space-separated; --json: a list of {name, law, sets, description}.
// The scripts that compare laws (scripts/compare-laws, scripts/robustness, scripts/results) read
// their list from here.
#include <cstdio>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "app/command.h"
#include "control/law_variants.h"

namespace pmvs::app {

CommandAction AddLawsCommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "laws", "List the law variants: every registered law and the variants its block names");
  auto json = std::make_shared<bool>(false);
  cmd->add_flag("--json", *json, "one JSON list of {name, law, sets, description}");
  return [json] {
    if (*json) {
      nlohmann::json out = nlohmann::json::array();
      for (const LawVariant& v : LawVariants()) {
        out.push_back({{"name", v.name}, {"law", v.law}, {"sets", v.sets},
                       {"description", v.description}});
      }
      std::printf("%s\n", out.dump(2).c_str());
      return kExitOk;
    }
    for (const LawVariant& v : LawVariants()) {
      std::string sets;
      for (const std::string& s : v.sets) sets += (sets.empty() ? "" : " ") + s;
      std::printf("%s\t%s\n", v.name.c_str(), sets.c_str());
    }
    return kExitOk;
  };
}

}  // namespace pmvs::app
