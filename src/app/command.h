// The pmvs command line: one file per subcommand (cmd_*.cc), listed in command_list.inc.
#pragma once
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace pmvs::app {

// Exit codes (README "Errors and statuses").
constexpr int kExitOk = 0;
constexpr int kExitRunFailed = 1;  // a run ended with a status other than converged
constexpr int kExitUsage = 2;      // usage and input errors
constexpr int kExitSetup = 3;      // GL or simulator could not start

// Throws InputError "OPTION: value K (TEXT) must be a finite number" for the first NaN or Inf
// among an option's numbers (CLI11 reads "nan" and "inf" as numbers).
void CheckFinite(const std::string& option, const std::vector<double>& values);

// A subcommand adds itself to the app and returns the action to run when it is chosen.
using CommandAction = std::function<int()>;
using CommandFactory = CommandAction (*)(CLI::App& app);

}  // namespace pmvs::app
