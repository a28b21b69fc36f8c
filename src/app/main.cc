#include <csignal>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "app/command.h"
#include "core/error.h"
#include "io/versions.h"
#include "core/simd_dispatch.h"
#include "robot/mujoco_handlers.h"

namespace pmvs::app {
void CheckFinite(const std::string& option, const std::vector<double>& values) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) {
      throw InputError(option + ": value " + std::to_string(i + 1) + " (" +
                       (std::isnan(values[i]) ? "nan" : values[i] > 0 ? "inf" : "-inf") +
                       ") must be a finite number");
    }
  }
}

namespace {

// The message on one line: a control character in an echoed key, value or path (a newline in a
// file name) is written as an escape, \n, \r, \t or \xHH (docs/reliability.md, "Exit codes").
std::string OneLine(const std::string& text) {
  std::string out;
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c < 0x20 || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      out += buf;
    } else {
      out += ch;
    }
  }
  return out;
}

}  // namespace

#define PMVS_COMMAND(factory) CommandAction factory(CLI::App& app);
#include "app/command_list.inc"
#undef PMVS_COMMAND
}  // namespace pmvs::app

int main(int argc, char** argv) {
  using namespace pmvs::app;
  // MuJoCo's errors become exceptions (one line below, exit 1) and its warnings one stderr line,
  // instead of MuJoCo's MUJOCO_LOG.TXT in the working folder (robot/mujoco_handlers.h).
  const pmvs::ScopedMujocoHandlers mujoco_handlers;
  // A closed pipe (`pmvs run | head -1`) is not a crash: a write to it fails with EPIPE, which
  // stops the progress output and nothing else; the run still writes its log and summary
  // (docs/reliability.md, "Output folders"). Campaign workers inherit the setting.
  std::signal(SIGPIPE, SIG_IGN);
  // The moment kernels are chosen once, here, from the CPU or PMVS_SIMD (core/simd_dispatch.h):
  // a bad PMVS_SIMD stops every command before it starts.
  try {
    pmvs::ActiveSimdPath();
  } catch (const pmvs::InputError& e) {
    std::fprintf(stderr, "pmvs: error: %s\n", OneLine(e.what()).c_str());
    return kExitUsage;
  }
  CLI::App app{"pmvs: photometric-moment visual servoing testbed"};
  app.set_version_flag("--version", pmvs::VersionLine(), "Print the version and the moment kernels in use");
  app.require_subcommand(0, 1);
  std::vector<std::pair<CLI::App*, CommandAction>> commands;
  const std::vector<CommandFactory> factories = {
#define PMVS_COMMAND(factory) &factory,
#include "app/command_list.inc"
#undef PMVS_COMMAND
  };
  for (CommandFactory f : factories) {
    const size_t before = app.get_subcommands({}).size();
    CommandAction action = f(app);
    commands.emplace_back(app.get_subcommands({}).at(before), std::move(action));
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e) == 0 ? kExitOk : kExitUsage;  // --help
    // A bad argument: one line on stderr, like every other input error (docs/reliability.md).
    std::string msg = e.what();
    for (char& ch : msg) if (ch == '\n' || ch == '\r') ch = ' ';
    std::fprintf(stderr, "pmvs: error: %s (see pmvs --help)\n", OneLine(msg).c_str());
    return kExitUsage;
  }
  try {
    for (auto& [sub, action] : commands) {
      if (sub->parsed()) return action();
    }
    // No subcommand: the default job, the paper's 6-DOF simulation, once `run` exists.
    for (auto& [sub, action] : commands) {
      if (sub->get_name() == "run") return action();
    }
    std::fputs(app.help().c_str(), stdout);
    return kExitUsage;
  } catch (const pmvs::InputError& e) {
    std::fprintf(stderr, "pmvs: error: %s\n", OneLine(e.what()).c_str());
    return kExitUsage;
  } catch (const pmvs::SetupError& e) {
    std::fprintf(stderr, "pmvs: setup error: %s\n", OneLine(e.what()).c_str());
    return kExitSetup;
  } catch (const pmvs::MathError& e) {
    std::fprintf(stderr, "pmvs: error: %s\n", OneLine(e.what()).c_str());
    return kExitUsage;
  } catch (const pmvs::MujocoError& e) {
    std::fprintf(stderr, "pmvs: %s\n", OneLine(e.what()).c_str());  // "pmvs: MuJoCo error: <message>"
    return kExitRunFailed;  // MuJoCo's own handler exits 1 too
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pmvs: internal error: %s\n", OneLine(e.what()).c_str());
    return kExitRunFailed;
  }
}
