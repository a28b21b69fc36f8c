// pmvs run [SCENARIO] [--out DIR] [--set key.path=value ...]: one servo run (README, "pmvs run").
// With no scenario it runs the embedded default, the paper's 6-DOF simulation.
#include <cstdio>
#include <string>
#include <vector>

#include "app/command.h"
#include "io/python_script.h"
#include "loop/servo_run.h"
#include "scenario/scenario.h"

namespace pmvs::app {
namespace {

struct RunArgs {
  std::string scenario, out, gl;
  std::vector<std::string> sets;
  bool quiet = false, no_frames = false, report = false, video = false, force = false;
};

int Run(const RunArgs& a) {
  std::vector<std::string> sets = a.sets;
  if (!a.gl.empty()) sets.push_back("camera.gl=" + a.gl);
  const Scenario sc = a.scenario.empty() ? LoadDefaultScenario(sets) : LoadScenario(a.scenario, sets);
  RunOptions opt;
  opt.out_dir = a.out;
  opt.progress = !a.quiet;
  opt.write_frames = !a.no_frames;
  opt.video = a.video;
  opt.force = a.force;
  const RunResult r = RunServo(sc, opt);
  const auto& pe = r.summary["final_pose_error"];
  std::printf("%s: %s after %d iterations, final error %.3f mm, %.4f deg -> %s/summary.json\n",
              sc.name.c_str(), r.summary["status"].get<std::string>().c_str(), r.iterations,
              pe["translation_norm_mm"].get<double>(), pe["rotation_norm_deg"].get<double>(),
              r.out_dir.c_str());
  if (a.report || sc.output.report) {
    const ScriptResult report = RunPythonScript("report.py", {"--", r.out_dir}, r.out_dir);
    if (!report.ok) {
      std::fprintf(stderr, "pmvs: the report could not be written (%s: %s)\n",
                   report.command.c_str(), report.error.c_str());
      return kExitRunFailed;
    }
  }
  // Success: arrived (converged or settled) within the scenario's success tolerance of the true
  // goal pose (docs/stop_rules.md, "Success by the true pose").
  return r.success ? kExitOk : kExitRunFailed;
}

}  // namespace

CommandAction AddRunCommand(CLI::App& app) {
  auto a = std::make_shared<RunArgs>();
  CLI::App* c = app.add_subcommand("run", "Run a servo scenario (default: the paper's 6-DOF simulation)");
  c->add_option("scenario", a->scenario, "scenario YAML (scenarios/README.md)");
  c->add_option("--out", a->out, "output directory (default: output.dir of the scenario)");
  c->add_option("--set", a->sets, "override a scenario key: key.path=value (repeatable)");
  c->add_option("--gl", a->gl, "GL backend: osmesa or egl (default: $PMVS_GL or osmesa)");
  c->add_flag("--quiet", a->quiet, "no progress output");
  c->add_flag("--no-frames", a->no_frames, "write no images (log and summary only)");
  c->add_flag("--force", a->force,
              "replace the outputs of an earlier run in the output folder (else refused)");
  c->add_flag("--report", a->report, "write RUN_DIR/report/ at the end (scripts/report.py)");
  c->add_flag("--video", a->video,
              "also render the overview camera to frames/overview_*.png (for report/run.mp4)");
  return [a] { return Run(*a); };
}

}  // namespace pmvs::app
