// pmvs.campaign: `pmvs campaign` from Python (docs/python.md). Campaigns of C++ laws run in worker
// processes of the pmvs executable beside the module, as `pmvs campaign --jobs N` does. A law
// registered from Python exists only in this process, so a campaign that names one runs its runs
// here, one at a time (CampaignOptions::run_here), and jobs > 1 is refused with a ValueError.
#include <set>

#include "campaign/campaign_config.h"
#include "campaign/campaign_plan.h"
#include "campaign/campaign_runner.h"
#include "control/servo_law.h"
#include "core/error.h"
#include "loop/servo_run.h"
#include "py_args.h"
#include "py_common.h"
#include "robot/mujoco_handlers.h"

namespace pmvs::python {
namespace {

struct PyCampaignResult {
  py::object summary, results;
  std::string out, message;
  std::vector<std::string> warnings;
  int exit_code = 0;
};

// The first Python law that a campaign's runs use, or "": the law of each law x variant's
// resolved scenario (the base, the campaign's and the variant's sets), however it was named.
std::string PythonLawOf(const campaign::CampaignConfig& c) {
  std::set<std::pair<int, int>> seen;
  for (const campaign::RunSpec& r : campaign::PlanRuns(c)) {
    if (!seen.insert({r.law, r.variant}).second) continue;
    const std::string law = LoadScenario(c.base_path, campaign::RunSets(c, r)).servo.law;
    if (IsRuntimeLaw(law)) return law;
  }
  return "";
}

// `pmvs run SCENARIO --out RUN_DIR --no-frames --quiet --set ...`, here.
void RunHere(const std::string& scenario, const std::vector<std::string>& sets,
             const std::string& run_dir) {
  RunOptions opt;
  opt.out_dir = run_dir;
  opt.progress = false;
  opt.write_frames = false;
  opt.force = true;  // the campaign's own run folder, as its workers' --force
  RunServo(LoadScenario(scenario, sets), opt);
}

// results.csv, the campaign's record of runs made in other processes, as {column: numpy array}:
// float64 for the numeric columns (empty cells NaN), str for the others (status, law, cause...).
py::object ReadResults(const std::string& path) {
  const py::object csv = py::module_::import("csv");
  const py::object io = py::module_::import("io");
  const py::object np = py::module_::import("numpy");
  py::dict text;
  const py::object f = io.attr("open")(path, "r", py::arg("newline") = "");
  const py::object reader = csv.attr("DictReader")(f);
  for (const py::handle row : reader) {
    for (const auto& [k, v] : py::reinterpret_borrow<py::dict>(row)) {
      if (!text.contains(k)) text[k] = py::list();
      text[k].cast<py::list>().append(v);
    }
  }
  f.attr("close")();
  py::dict cols;
  for (const auto& [k, v] : text) {
    std::vector<double> numbers;
    bool numeric = true, any = false;
    for (const py::handle cell : v.cast<py::list>()) {
      const std::string s = cell.cast<std::string>();
      if (s.empty()) { numbers.push_back(NAN); continue; }
      char* end = nullptr;
      const double x = std::strtod(s.c_str(), &end);
      if (*end != '\0') { numeric = false; break; }
      numbers.push_back(x);
      any = true;
    }
    cols[k] = numeric && any ? np.attr("array")(numbers, "float64") : np.attr("array")(v, "str");
  }
  return cols;
}

PyCampaignResult Campaign(const py::object& path_arg, const py::object& out_arg,
                          const py::object& jobs_arg, const py::object& set,
                          const py::object& progress_arg, const py::object& resume,
                          const py::object& plot) {
  const std::optional<std::string> path = PathArg(path_arg, "path");
  const std::optional<std::string> out = PathArg(out_arg, "out");
  if (!path) throw py::type_error("path: must be a campaign file (str or os.PathLike), got None");
  if (!out) throw py::type_error("out: must be a folder (str or os.PathLike), got None");
  const int jobs = static_cast<int>(IntArg(jobs_arg, "jobs", 1, 4096));
  const std::vector<std::string> sets = SetsArg(set, "set");
  const bool progress = BoolArg(progress_arg, "progress");
  campaign::CampaignOptions opt;
  opt.resume = BoolArg(resume, "resume");
  opt.plot = BoolArg(plot, "plot");
  const ScopedMujocoHandlers mujoco_handlers;  // a run made here is one crashed run, not the end
  const campaign::CampaignConfig c = campaign::LoadCampaign(*path, sets);
  opt.out_dir = *out;
  opt.jobs = jobs;
  if (progress) opt.progress = [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); };
  const std::string law = PythonLawOf(c);
  if (!law.empty()) {
    if (jobs != 1) {
      throw InputError("jobs=" + std::to_string(jobs) + ": law " + law +
                       " is a Python law, which exists only in this process: a campaign with "
                       "one runs its runs here, one at a time (jobs=1)");
    }
    opt.run_here = &RunHere;
  } else {
    opt.worker_exe = PmvsExecutable();
    if (opt.worker_exe.empty()) {
      throw SetupError("the pmvs executable was not found beside the module (" + ModuleFolder() +
                       "); campaigns of C++ laws run it as their workers");
    }
  }
  campaign::CampaignOutcome o;
  {
    const SignalGuard signals;
    py::gil_scoped_release nogil;
    o = campaign::RunCampaign(c, opt);
  }
  PyCampaignResult r;
  r.out = opt.out_dir;
  r.message = o.summary;
  r.warnings = o.warnings;
  r.exit_code = o.exit_code;
  const py::object json = py::module_::import("json");
  const py::object f = py::module_::import("io").attr("open")(r.out + "/summary.json");
  r.summary = json.attr("load")(f);
  f.attr("close")();
  r.results = ReadResults(r.out + "/results.csv");
  return r;
}

}  // namespace

void BindCampaign(py::module_& m) {
  py::class_<PyCampaignResult>(m, "CampaignResult", "A finished campaign")
      .def_readonly("summary", &PyCampaignResult::summary, "summary.json as a dict")
      .def_readonly("results", &PyCampaignResult::results, "results.csv as {column: numpy array}: float64, or str")
      .def_readonly("out", &PyCampaignResult::out)
      .def_readonly("message", &PyCampaignResult::message, "the line `pmvs campaign` prints")
      .def_readonly("warnings", &PyCampaignResult::warnings)
      .def_readonly("exit_code", &PyCampaignResult::exit_code, "pmvs campaign's: 0 or 1");
  m.def("campaign", &Campaign, py::arg("path"), py::arg("out"), py::arg("jobs") = 1,
        py::arg("set") = py::list(), py::arg("progress") = false,
        py::arg("resume") = false, py::arg("plot") = true,
        "A campaign, as `pmvs campaign PATH --out OUT --jobs JOBS --set ...`; with a Python law "
        "its runs go one at a time in this process (jobs must be 1).");
}

}  // namespace pmvs::python
