// pmvs.Session: one servo run a frame at a time (loop/servo_session.h), with Gymnasium's Env
// conventions and no dependency on gymnasium (docs/python.md, "Sessions"):
//   obs, info = s.reset(seed=None, options=None)
//   obs, reward, terminated, truncated, info = s.step(v)
// obs: the law's input image, the controller's intrinsics and the active law's s, error (s - s*,
// wrapped as the law wraps it) and L; info: the true pose error, the law's own twist, and once the
// run has ended its status and stop rule. reward is minus the feature error norm. The second and
// later resets keep the world (ServoSession::Reset); options and the initial-pose sampler are
// python/py_reset_options.h's. Nothing is written unless out= is given.
#include <memory>
#include <optional>

#include "campaign/pose_sampler.h"
#include "core/error.h"
#include "loop/servo_session.h"
#include "py_args.h"
#include "py_common.h"
#include "py_reset_options.h"
#include "robot/mujoco_handlers.h"

namespace pmvs::python {
namespace {

py::array_t<std::uint8_t> RgbArray(const RgbImage& rgb) {
  py::array_t<std::uint8_t> a({rgb.height, rgb.width, 3});
  std::copy(rgb.data.data(), rgb.data.data() + rgb.data.size(), a.mutable_data());
  return a;
}

// What a run of a session uses beyond its scenario: nothing written unless out= asks for it.
RunOptions SessionOptions(const std::string& out, bool frames, bool depth) {
  RunOptions opt;
  opt.render_depth = depth;
  opt.progress = false;
  opt.write_frames = frames;
  opt.handle_signals = false;  // Ctrl-C stays Python's KeyboardInterrupt, between steps
  opt.keep_log = true;         // Session.log
  opt.write_files = !out.empty();
  opt.force = true;            // each reset's episode replaces the last one in the folder
  opt.out_dir = out;
  return opt;
}

class Session {
 public:
  Session(const py::object& scenario, const py::object& set, const py::object& out,
          const py::object& frames, const py::object& initial_sampler,
          const py::object& image_dtype, const py::object& depth)
      : scenario_arg_(scenario),
        sets_(SetsArg(set, "set")),
        scenario_(LoadScenarioArg(scenario, sets_)),
        out_(PathArg(out, "out").value_or("")),
        frames_(BoolArg(frames, "frames")),
        depth_(BoolArg(depth, "depth")) {
    const std::string dtype = StrArg(image_dtype, "image_dtype");
    if (dtype != "float32" && dtype != "uint8") {
      throw py::value_error("image_dtype: must be float32 or uint8, got '" + dtype + "'");
    }
    bytes_ = dtype == "uint8";
    if (auto c = SamplerArg(initial_sampler, "initial_sampler")) {
      sampler_.emplace(*c);
    }
  }
  // A run that cannot be written out at the end (a full disk) must not end the interpreter:
  // close() raises it; the destructor, which must not throw, drops it.
  ~Session() {
    try {
      Close();
    } catch (...) {
    }
  }

  py::tuple Reset(const py::object& seed_arg, const py::object& options) {
    std::optional<std::uint64_t> seed;
    if (!seed_arg.is_none()) seed = IntArg(seed_arg, "seed", 0, INT64_MAX);
    const ResetOptions o = ResetOptionsArg(options);
    Scenario sc = scenario_;
    if (!o.sets.empty()) {
      std::vector<std::string> sets = sets_;
      sets.insert(sets.end(), o.sets.begin(), o.sets.end());
      sc = LoadScenarioArg(scenario_arg_, sets);
    }
    if (seed) sc.perturbations.sensor.seed = *seed;
    if (sampler_) {
      if (seed) sampler_->Seed(*seed);
      const campaign::PoseSample& p = sampler_->Next();
      sc.initial.translation_m = p.dT;
      sc.initial.rotation_deg = p.dR;
    }
    if (o.translation_m) sc.initial.translation_m = *o.translation_m;
    if (o.rotation_deg) sc.initial.rotation_deg = *o.rotation_deg;
    initial_ = sc.initial;
    const RunOptions opt = SessionOptions(out_, frames_, depth_);
    const ScopedMujocoHandlers mujoco_handlers;
    ended_summary_ = py::none();
    ended_log_ = py::none();
    {
      py::gil_scoped_release nogil;
      try {
        // The same world from the second reset on (ServoSession::Reset).
        if (s_) s_->Reset(sc, opt);
        else s_ = std::make_unique<ServoSession>(sc, opt);
      } catch (...) {
        s_.reset();
        throw;
      }
    }
    py::dict info = Info();
    info["initial"] = py::dict(py::arg("translation_m") = Eigen::VectorXd(initial_.translation_m),
                               py::arg("rotation_deg") = Eigen::VectorXd(initial_.rotation_deg));
    return py::make_tuple(Observation(), info);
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

  // summary.json and log.csv's columns of the ended run: None while a run goes on, and those of
  // the last run after close().
  py::object Summary() const {
    if (!s_) return ended_summary_;
    if (!s_->done()) return py::none();
    return JsonToPy(const_cast<ServoSession&>(*s_).Finish().summary);
  }
  py::object Log() const {
    if (!s_) return ended_log_;
    if (!s_->done()) return py::none();
    return LogArrays(const_cast<ServoSession&>(*s_).Finish().log);
  }

  std::string Out() const { return out_; }
  // The scenario as resolved (summary.json's "scenario"), without a reset's options.
  py::object ScenarioDict() const { return JsonToPy(ToJson(scenario_)); }

  void Close() {
    if (!s_) return;
    std::unique_ptr<ServoSession> s = std::move(s_);  // closed once, even if Finish throws
    const RunResult& r = s->Finish();
    ended_summary_ = JsonToPy(r.summary);
    ended_log_ = LogArrays(r.log);
  }

 private:
  py::dict Observation() const {
    const ServoCommand& c = s_->command();
    py::dict obs;
    if (bytes_) obs["image"] = ToByteArray(s_->image());
    else obs["image"] = ToUnitArray(s_->image());
    obs["k"] = s_->intrinsics();
    if (depth_) obs["depth"] = DepthArray(*s_->depth());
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
                                  py::arg("rotation_norm_deg") = pe.rotation_norm_deg(),
                                  py::arg("translation_mm") = Eigen::VectorXd(pe.translation_mm),
                                  py::arg("rotation_deg") = Eigen::VectorXd(pe.rotation_deg));
    info["command"] = Eigen::VectorXd(c.v);  // the law's own twist for this frame
    info["error_norm"] = c.error_norm;
    info["law_status"] = LawStatusName(c.status);
    const Eigen::Matrix4d pose = s_->camera_pose().matrix();
    info["camera_pose"] = pose;  // world_T_camera, CV camera frame
    const FrameRecord& rec = s_->record();
    info["q"] = rec.q;
    info["qdot"] = rec.qdot;
    const FrameMotion& motion = s_->motion();
    info["achieved_twist"] = Eigen::VectorXd(motion.achieved);  // over the frame that led here
    info["velocity_scale"] = motion.velocity_scale;
    info["joint_limit"] = rec.joint_limit;
    if (s_->done()) {
      const nlohmann::json& summary = const_cast<ServoSession&>(*s_).Finish().summary;
      info["status"] = summary["status"].get<std::string>();
      info["stop_rule"] = summary["stop_rule"].get<std::string>();
      info["success"] = summary["success"].get<bool>();
    }
    return info;
  }

  py::object scenario_arg_;
  std::vector<std::string> sets_;
  Scenario scenario_;
  std::string out_;
  bool frames_ = false;
  bool bytes_ = false;  // obs["image"] as uint8 0..255 rather than float32 [0, 1]
  bool depth_ = false;  // obs["depth"]: the frame's metric depth
  std::optional<campaign::PoseSampler> sampler_;
  InitialConfig initial_;
  std::unique_ptr<ServoSession> s_;
  py::object ended_summary_ = py::none(), ended_log_ = py::none();
};

}  // namespace

void BindSession(py::module_& m) {
  py::class_<Session>(m, "Session",
                      "One servo run a frame at a time, with Gymnasium's Env conventions "
                      "(docs/python.md, \"Sessions\")")
      .def(py::init<const py::object&, const py::object&, const py::object&, const py::object&,
                    const py::object&, const py::object&, const py::object&>(),
           py::arg("scenario") = py::none(), py::arg("set") = py::list(),
           py::arg("out") = py::none(), py::arg("frames") = false,
           py::arg("initial_sampler") = py::none(), py::arg("image_dtype") = "float32",
           py::arg("depth") = false)
      .def("reset", &Session::Reset, py::arg("seed") = py::none(), py::arg("options") = py::none(),
           "(obs, info): a new run in the same world (the MuJoCo model and GL context kept): "
           "teach, go to the initial pose, observe frame 0. seed seeds the sensor noise "
           "(perturbations.sensor.seed) and the initial_sampler's draws; options: "
           "{'initial': {'translation_m': [3], 'rotation_deg': [3]}, 'set': ['key=value', ...]} "
           "(initial.*, desired.*, servo.*, success.*, perturbations.* only).")
      .def("step", &Session::Step, py::arg("v"),
           "(obs, reward, terminated, truncated, info): the camera twist v (6, the controller's "
           "camera frame) for one frame, then the next frame. terminated: a stop rule ended the "
           "run; truncated: servo.max_iterations did.")
      .def("render", &Session::Render, "The camera's RGB view now, H x W x 3 uint8.")
      .def("close", &Session::Close, "End the run (status interrupted if it had not ended); "
                                     "writes summary.json")
      .def_property_readonly("summary", &Session::Summary,
                             "summary.json of the ended run (kept after close()), or None")
      .def_property_readonly("log", &Session::Log,
                             "log.csv of the ended run as {column: numpy array}, as pmvs.run's "
                             "(kept after close()), or None")
      .def_property_readonly("out", &Session::Out, "the run folder given as out= ('' for none)")
      .def_property_readonly("scenario", &Session::ScenarioDict,
                             "the scenario as resolved, a dict as summary.json's 'scenario'")
      .def("__enter__", [](Session& s) -> Session& { return s; })
      .def("__exit__", [](Session& s, py::args) { s.Close(); });
}

}  // namespace pmvs::python
