// The pmvs command line: one file per subcommand (cmd_*.cc), listed in command_list.inc.
#pragma once
#include <functional>

#include <CLI/CLI.hpp>

namespace pmvs::app {

// Exit codes (README "Errors and statuses").
constexpr int kExitOk = 0;
constexpr int kExitRunFailed = 1;  // a run ended with a status other than converged
constexpr int kExitUsage = 2;      // usage and input errors
constexpr int kExitSetup = 3;      // GL or simulator could not start

// A subcommand adds itself to the app and returns the action to run when it is chosen.
using CommandAction = std::function<int()>;
using CommandFactory = CommandAction (*)(CLI::App& app);

}  // namespace pmvs::app
