// pmvs.Session: one servo run a frame at a time (loop/servo_session.h), with Gymnasium's Env
// conventions and no dependency on gymnasium (docs/python.md, "Sessions"):
//   obs, info = s.reset(seed=None)
//   obs, reward, terminated, truncated, info = s.step(v)
// obs: the law's input image, the controller's intrinsics and the active law's s, error (s - s*,
// wrapped as the law wraps it) and L; info: the true pose error, the law's own twist, and once the
// run has ended its status and stop rule. reward is minus the feature error norm.
#include <cstdlib>
#include <filesystem>
#include <memory>

#include "core/error.h"
#include "loop/servo_session.h"
#include "py_args.h"
#include "py_common.h"
#include "robot/mujoco_handlers.h"

namespace pmvs::python {
namespace {

namespace fs = std::filesystem;

py::array_t<std::uint8_t> RgbArray(const RgbImage& rgb) {
  py::array_t<std::uint8_t> a({rgb.height, rgb.width, 3});
  std::copy(rgb.data.data(), rgb.data.data() + rgb.data.size(), a.mutable_data());
  return a;
}

class Session {
 public:
  Session(const py::object& scenario, const py::object& set, const py::object& out,
          const py::object& frames)
      : scenario_(LoadScenarioArg(scenario, SetsArg(set, "set"))),
        out_(PathArg(out, "out").value_or("")),
        frames_(BoolArg(frames, "frames")) {}
  // A run that cannot be written out at the end (a full disk) must not end the interpreter:
  // close() raises it; the destructor, which must not throw, drops it.
  ~Session() {
    try {
      Close();
    } catch (...) {
    }
  }

  py::tuple Reset(const py::object& seed, const py::object& options) {
    const ScopedMujocoHandlers mujoco_handlers;
    Close();
    Scenario sc = scenario_;
    if (!seed.is_none()) sc.perturbations.sensor.seed = IntArg(seed, "seed", 0, INT64_MAX);
    RunOptions opt;
    opt.progress = false;
    opt.write_frames = frames_;
    opt.handle_signals = false;  // Ctrl-C stays Python's KeyboardInterrupt, between steps
    if (out_.empty()) {
      // Nothing asked for: the run's files go to a folder of its own under $TMPDIR, removed
      // when the run is closed.
      const char* tmp = std::getenv("TMPDIR");
      std::string dir = (tmp && *tmp ? std::string(tmp) : std::string("/tmp")) + "/pmvs_session_XXXXXX";
      if (!mkdtemp(dir.data())) throw SetupError("pmvs.Session: cannot make a folder under $TMPDIR");
      scratch_ = opt.out_dir = dir;
    } else {
      opt.out_dir = out_;
    }
    {
      py::gil_scoped_release nogil;
      s_ = std::make_unique<ServoSession>(sc, opt);
    }
    return py::make_tuple(Observation(), Info());
  }

  py::tuple Step(const py::object& v_arg) {
    const Eigen::VectorXd v =
        NumbersArg(v_arg, "v", 6, "a camera twist of 6 numbers (vx vy vz wx wy wz)");
    if (!s_) throw std::runtime_error("pmvs.Session.step: call reset() first");
    if (s_->done()) throw std::runtime_error("pmvs.Session.step: the run has ended; call reset()");
    const ScopedMujocoHandlers mujoco_handlers;
    {
      py::gil_scoped_release nogil;
      s_->Step(Vector6d(v));
      if (s_->done()) s_->Finish();
    }
    const double reward = -s_->command().error_norm;
    const bool truncated = s_->truncated();
    return py::make_tuple(Observation(), reward, s_->done() && !truncated, truncated, Info());
  }

  py::array_t<std::uint8_t> Render() {
    if (!s_) throw std::runtime_error("pmvs.Session.render: call reset() first");
    const ScopedMujocoHandlers mujoco_handlers;
    RgbImage rgb;
    {
      py::gil_scoped_release nogil;
      rgb = s_->RenderRgb();
    }
    return RgbArray(rgb);
  }

  // summary.json of the ended run (None before it ends).
  py::object Summary() const {
    if (!s_ || !s_->done()) return py::none();
    return JsonToPy(const_cast<ServoSession&>(*s_).Finish().summary);
  }

  std::string Out() const { return out_; }

  void Close() {
    if (s_) {
      std::unique_ptr<ServoSession> s = std::move(s_);  // closed once, even if Finish throws
      s->Finish();
    }
    if (!scratch_.empty()) {
      std::error_code ec;
      fs::remove_all(scratch_, ec);
      scratch_.clear();
    }
  }

 private:
  py::dict Observation() const {
    const ServoCommand& c = s_->command();
    py::dict obs;
    obs["image"] = ToUnitArray(s_->image());
    obs["k"] = s_->intrinsics();
    obs["s"] = c.s;
    obs["error"] = c.e;
    obs["L"] = s_->law().InteractionMatrix();
    return obs;
  }

  py::dict Info() const {
    const ServoCommand& c = s_->command();
    const PoseError pe = s_->pose_error();
    py::dict info;
    info["iteration"] = s_->iteration();
    info["pose_error"] = py::dict(py::arg("translation_norm_mm") = pe.translation_norm_mm(),
                                  py::arg("rotation_norm_deg") = pe.rotation_norm_deg());
    info["command"] = Eigen::VectorXd(c.v);  // the law's own twist for this frame
    info["error_norm"] = c.error_norm;
    info["law_status"] = LawStatusName(c.status);
    if (s_->done()) {
      const nlohmann::json& summary = const_cast<ServoSession&>(*s_).Finish().summary;
      info["status"] = summary["status"].get<std::string>();
      info["stop_rule"] = summary["stop_rule"].get<std::string>();
      info["success"] = summary["success"].get<bool>();
    }
    return info;
  }

  Scenario scenario_;
  std::string out_;
  bool frames_ = false;
  std::string scratch_;
  std::unique_ptr<ServoSession> s_;
};

}  // namespace

void BindSession(py::module_& m) {
  py::class_<Session>(m, "Session",
                      "One servo run a frame at a time, with Gymnasium's Env conventions "
                      "(docs/python.md, \"Sessions\")")
      .def(py::init<const py::object&, const py::object&, const py::object&, const py::object&>(),
           py::arg("scenario") = py::none(), py::arg("set") = py::list(),
           py::arg("out") = py::none(), py::arg("frames") = false)
      .def("reset", &Session::Reset, py::arg("seed") = py::none(), py::arg("options") = py::none(),
           "(obs, info): teach, go to the initial pose, observe frame 0. seed, when given, seeds "
           "the sensor noise (perturbations.sensor.seed).")
      .def("step", &Session::Step, py::arg("v"),
           "(obs, reward, terminated, truncated, info): the camera twist v (6, the controller's "
           "camera frame) for one frame, then the next frame. terminated: a stop rule ended the "
           "run; truncated: servo.max_iterations did.")
      .def("render", &Session::Render, "The camera's RGB view now, H x W x 3 uint8.")
      .def("close", &Session::Close, "End the run (status interrupted if it had not ended); "
                                     "writes summary.json")
      .def_property_readonly("summary", &Session::Summary, "summary.json of the ended run, or None")
      .def_property_readonly("out", &Session::Out, "the run folder given as out= ('' for none)")
      .def("__enter__", [](Session& s) -> Session& { return s; })
      .def("__exit__", [](Session& s, py::args) { s.Close(); });
}

}  // namespace pmvs::python
