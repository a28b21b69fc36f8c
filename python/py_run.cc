// pmvs.render and pmvs.run: the scenario pipeline of `pmvs render` and `pmvs run`, in this process
// (docs/python.md). A run releases the GIL; a Python law takes it back inside each of its calls.
#include <optional>
#include <utility>

#include "core/error.h"
#include "io/share_dir.h"
#include "loop/frame_observer.h"
#include "plant/world_resolve.h"
#include "loop/interrupt.h"
#include "loop/servo_run.h"
#include "plant/servo_plant.h"
#include "py_args.h"
#include "py_common.h"
#include "robot/mujoco_handlers.h"
#include "scenario/scenario_poses.h"

namespace pmvs::python {
namespace {

struct PyRunResult {
  py::object summary, log;
  std::string out;
  std::string repr() const {
    return "pmvs.RunResult(status='" + std::string(py::str(summary["status"])) + "', out='" + out +
           "')";
  }
};

py::object Render(const py::object& scenario, const py::object& initial_arg, const py::object& set,
                  const py::object& depth_arg) {
  const bool initial = BoolArg(initial_arg, "initial");
  const bool with_depth = BoolArg(depth_arg, "depth");
  const std::vector<std::string> sets = SetsArg(set, "set");
  const ScopedMujocoHandlers mujoco_handlers;  // a MuJoCo error raises RuntimeError (module.cc)
  const Scenario sc = ResolveWorld(LoadScenarioArg(scenario, sets));
  RgbImage rgb;
  DepthImage depth;
  {
    py::gil_scoped_release nogil;
    std::unique_ptr<ServoPlant> w = MakeServoPlant(sc);
    w->PlaceCamera(w->world_T_target() *
                   (initial ? InitialTargetPose(sc) : DesiredTargetPose(sc)).inverse());
    rgb = w->RenderRgb();
    if (with_depth) {
      GrayImage gray;
      w->RenderGrayDepth(&gray, &depth);
    }
  }
  py::array_t<std::uint8_t> a({rgb.height, rgb.width, 3});
  std::copy(rgb.data.data(), rgb.data.data() + rgb.data.size(), a.mutable_data());
  if (with_depth) return py::make_tuple(a, DepthArray(depth));
  return a;
}

}  // namespace

// log.csv's columns from the run's in-memory rows: float64 arrays, str arrays for the text columns
// (law_status, phase).
py::dict LogArrays(const std::vector<CsvLog::TableColumn>& table) {
  const py::object np = py::module_::import("numpy");
  py::dict log;
  for (const CsvLog::TableColumn& c : table) {
    if (c.text) {
      log[py::str(c.name)] = np.attr("array")(c.texts, "str");
    } else {
      py::array_t<double> a(static_cast<py::ssize_t>(c.numbers.size()));
      std::copy(c.numbers.begin(), c.numbers.end(), a.mutable_data());
      log[py::str(c.name)] = a;
    }
  }
  return log;
}

namespace {

// pmvs.run's on_frame: a Python callable as an observer of the run (loop/frame_observer.h), called
// with the GIL taken back, with one dict per observed frame. What it raises ends the run (status
// interrupted) and is raised again once the run has written its outputs.
class PythonFrameObserver : public FrameObserver {
 public:
  explicit PythonFrameObserver(py::object f) : f_(std::move(f)) {}
  void Observed(const ObservedFrame& fr) override {
    if (error_) return;
    py::gil_scoped_acquire gil;
    try {
      py::dict d;
      d["iteration"] = fr.iteration;
      d["t"] = fr.t;
      d["image"] = ToUnitArray(*fr.image);
      if (fr.depth) d["depth"] = DepthArray(*fr.depth);
      d["s"] = fr.command->s;
      d["error"] = fr.command->e;
      d["v"] = Eigen::VectorXd(fr.command->v);
      d["error_norm"] = fr.command->error_norm;
      d["translation_mm"] = Eigen::VectorXd(fr.record->pose.translation_mm);
      d["rotation_deg"] = Eigen::VectorXd(fr.record->pose.rotation_deg);
      d["camera_pose"] = Eigen::Matrix4d(fr.camera_pose.matrix());
      d["stopping"] = fr.stopping;
      f_(d);
    } catch (py::error_already_set& e) {
      error_.emplace(std::move(e));
      RequestInterrupt();
    }
  }
  // Raises what the callable raised, if it did.
  void Rethrow() {
    if (error_) {
      py::error_already_set e = std::move(*error_);
      error_.reset();
      throw e;
    }
  }
  ~PythonFrameObserver() override {
    py::gil_scoped_acquire gil;
    f_ = py::object();
    error_.reset();
  }

 private:
  py::object f_;
  std::optional<py::error_already_set> error_;
};

PyRunResult Run(const py::object& scenario, const py::object& out, const py::object& set,
                const py::object& frames, const py::object& progress,
                const py::object& force, const py::object& on_frame, const py::object& depth) {
  const std::vector<std::string> sets = SetsArg(set, "set");
  RunOptions opt;
  opt.out_dir = PathArg(out, "out").value_or("");
  opt.progress = BoolArg(progress, "progress");
  opt.write_frames = BoolArg(frames, "frames");
  opt.force = BoolArg(force, "force");
  opt.render_depth = BoolArg(depth, "depth");
  std::optional<PythonFrameObserver> observer;
  if (!on_frame.is_none()) {
    if (!PyCallable_Check(on_frame.ptr())) {
      throw py::type_error("on_frame: must be a callable taking one dict, got " +
                           std::string(py::str(py::type::of(on_frame).attr("__name__"))));
    }
    observer.emplace(on_frame);
    opt.observers.push_back(&*observer);
  }
  const ScopedMujocoHandlers mujoco_handlers;  // a MuJoCo error raises RuntimeError (module.cc)
  const Scenario sc = LoadScenarioArg(scenario, sets);
  opt.keep_log = true;
  RunResult r;
  {
    const SignalGuard signals;  // Python's SIGINT handler is back afterwards
    py::gil_scoped_release nogil;
    ClearInterrupt();
    r = RunServo(sc, opt);
    ClearInterrupt();
  }
  if (observer) observer->Rethrow();
  return {JsonToPy(r.summary), LogArrays(r.log), r.out_dir};
}

}  // namespace

void BindRun(py::module_& m) {
  py::class_<PyRunResult>(m, "RunResult", "A finished run: summary (summary.json), log (log.csv), out")
      .def_readonly("summary", &PyRunResult::summary, "summary.json as a dict")
      .def_readonly("log", &PyRunResult::log, "log.csv as {column: numpy array}")
      .def_readonly("out", &PyRunResult::out, "the run folder")
      .def("__repr__", &PyRunResult::repr);
  m.def("render", &Render, py::arg("scenario") = py::none(), py::arg("initial") = false,
        py::arg("set") = py::list(), py::arg("depth") = false,
        "The camera image of a scenario (path, dict or None for the built-in one), H x W x 3 "
        "uint8: the desired view, or the initial one; as `pmvs render`. depth=True: (image, "
        "depth), the metric depth H x W float32 in metres, 0 where nothing is seen.");
  m.def("run", &Run, py::arg("scenario") = py::none(), py::arg("out") = py::none(),
        py::arg("set") = py::list(), py::arg("frames") = false, py::arg("progress") = false,
        py::arg("force") = false, py::arg("on_frame") = py::none(), py::arg("depth") = false,
        "One servo run in this process, through the loop of `pmvs run`; out defaults to the "
        "scenario's output.dir, and force=True replaces an earlier run's outputs there (as "
        "--force). A run's own status is in .summary['status'], not an exception. on_frame: "
        "called with a dict per frame (iteration, t, image, depth with depth=True, s, error, v, "
        "error_norm, translation_mm, rotation_deg, camera_pose, stopping); what it raises ends "
        "the run (interrupted) and is raised after it.");
}

}  // namespace pmvs::python
