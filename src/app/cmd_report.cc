// pmvs report RUN_DIR: writes RUN_DIR/report/ (figures of the paper's Fig. 2, montage, run.mp4
// when the run was made with --video, report.html) with scripts/report.py (docs/report.md).
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "app/command.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "io/python_script.h"

namespace pmvs::app {
namespace {

struct ReportArgs {
  std::string run_dir;
  bool no_video = false;
};

int Report(const ReportArgs& a) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(a.run_dir)) throw InputError("no such run directory: " + a.run_dir);
  const std::string summary = (fs::path(a.run_dir) / "summary.json").string();
  if (!fs::is_regular_file(summary)) throw InputError("no summary.json in the run directory: " + summary);
  // report/ and its files are written by name: none may be a link (io/atomic_file.h).
  const std::string report = (fs::path(a.run_dir) / "report").string();
  RefuseLink(report);
  RefuseLinksIn(report);
  std::vector<std::string> args;
  if (a.no_video) args.push_back("--no-video");
  args.insert(args.end(), {"--", a.run_dir});  // a folder named "-x" is not an option
  const ScriptResult r = RunPythonScript("report.py", args, a.run_dir);
  if (!r.ok) {
    std::fprintf(stderr, "pmvs: the report could not be written (%s: %s)\n", r.command.c_str(),
                 r.error.c_str());
    return kExitRunFailed;
  }
  return kExitOk;
}

}  // namespace

CommandAction AddReportCommand(CLI::App& app) {
  auto a = std::make_shared<ReportArgs>();
  CLI::App* c = app.add_subcommand(
      "report", "Write RUN_DIR/report/: Fig. 2 panels, montage, video, report.html");
  c->add_option("run_dir", a->run_dir, "a directory written by pmvs run")->required();
  c->add_flag("--no-video", a->no_video, "skip run.mp4 even when overview frames exist");
  return [a] { return Report(*a); };
}

}  // namespace pmvs::app
