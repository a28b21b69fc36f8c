#include "io/python_script.h"

#include <spawn.h>
#include <stdlib.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "io/share_dir.h"

extern char** environ;

namespace pmvs {

std::string ScriptPath(const std::string& name) {
  if (!name.empty() && name[0] == '/') return name;
  // The share folder (io/share_dir.h): the source tree for a build-tree binary, share/pmvs once
  // installed. Without one, a path that says so, which the interpreter's error then shows.
  const std::string& share = ShareDir();
  return (share.empty() ? "<no pmvs share folder: " + ShareDirCandidates() + ">" : share) +
         "/scripts/" + name;
}

ScriptResult RunPythonScript(const std::string& name, const std::vector<std::string>& args,
                             const std::string& out_dir) {
  // -B: no __pycache__ beside the scripts' modules (the share folder is pmvs's, not the run's;
  // Python's command-line options, "-B").
  std::vector<std::string> words = {kPython, "-B", ScriptPath(name)};
  words.insert(words.end(), args.begin(), args.end());
  ScriptResult r;
  std::vector<char*> argv;
  for (std::string& w : words) {
    r.command += (r.command.empty() ? "" : " ") + w;
    argv.push_back(w.data());
  }
  argv.push_back(nullptr);
  std::fflush(nullptr);  // what this process printed comes before the script's output
  std::string scratch;
  std::vector<std::string> env_words;
  std::vector<char*> env;
  if (!out_dir.empty()) {
    scratch = out_dir + "/.pmvs-script-XXXXXX";
    if (::mkdtemp(scratch.data()) == nullptr) {
      r.error = "cannot make a temporary folder in " + out_dir + ": " + std::strerror(errno);
      return r;
    }
    const char* const replaced[] = {"MPLCONFIGDIR=", "XDG_CACHE_HOME=", "XDG_CONFIG_HOME="};
    for (char** e = environ; *e != nullptr; ++e) {
      bool keep = true;
      for (const char* v : replaced) keep = keep && std::strncmp(*e, v, std::strlen(v)) != 0;
      if (keep) env_words.push_back(*e);
    }
    for (const char* v : replaced) env_words.push_back(v + scratch);
    for (std::string& w : env_words) env.push_back(w.data());
    env.push_back(nullptr);
  }
  pid_t pid = 0;
  const int rc =
      posix_spawn(&pid, kPython, nullptr, nullptr, argv.data(), env.empty() ? environ : env.data());
  const auto remove_scratch = [&] {
    std::error_code ec;
    if (!scratch.empty()) std::filesystem::remove_all(scratch, ec);
  };
  if (rc != 0) {
    remove_scratch();
    r.error = std::string("cannot start ") + kPython + ": " + std::strerror(rc);
    return r;
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {  // a signal handler without SA_RESTART (loop/interrupt.h) interrupts it
      r.error = std::string("waitpid: ") + std::strerror(errno);
      return r;  // the script may still run: its folder stays
    }
  }
  remove_scratch();
  if (WIFEXITED(status)) {
    r.ok = WEXITSTATUS(status) == 0;
    if (!r.ok) r.error = "exit status " + std::to_string(WEXITSTATUS(status));
  } else if (WIFSIGNALED(status)) {
    r.error = "killed by signal " + std::to_string(WTERMSIG(status));
  }
  return r;
}

}  // namespace pmvs
