// The project's Python scripts (scripts/report.py, scripts/campaign_plot.py), run by Debian's
// interpreter /usr/bin/python3, which has numpy and matplotlib (README, "Dependencies"). One way
// to call them: fork + exec with an argument vector (posix_spawn), so no shell parses a path and
// no quoting is needed.
#pragma once
#include <string>
#include <vector>

namespace pmvs {

// The interpreter every script runs under.
inline constexpr const char* kPython = "/usr/bin/python3";

// The path of scripts/NAME in pmvs's share folder (io/share_dir.h); an absolute NAME is
// returned as it is.
std::string ScriptPath(const std::string& name);

struct ScriptResult {
  bool ok = false;      // the script ran and exited with status 0
  std::string command;  // the command line, for messages (arguments joined by spaces)
  std::string error;    // why not ok: "exit status 1", "killed by signal 9", "cannot start ..."
};

// Runs kPython -B ScriptPath(NAME) ARGS... (-B: no bytecode written beside the scripts) with this
// process's stdout, stderr and environment and waits for it. Never throws; a script that cannot
// start or fails is reported in the result.
// With `out_dir` (the folder the script writes into), matplotlib's config and cache folder
// (MPLCONFIGDIR) and the XDG cache and config folders point at a temporary folder made inside it
// and removed afterwards: the script writes nothing under HOME (README, "Outputs").
ScriptResult RunPythonScript(const std::string& name, const std::vector<std::string>& args,
                             const std::string& out_dir = "");

}  // namespace pmvs
