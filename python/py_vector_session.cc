// pmvs.VectorSession: n runs of one scenario stepped together in C++ (docs/python.md,
// "Training"), as Gymnasium's vector envs are: one call steps every run with the GIL released and
// returns stacked arrays; a run that ends is reset at once, in the same world
// (ServoSession::Reset), so the observation it returns is its next run's frame 0 and infos say
// how the ended run finished. Runs on the ray-cast plant are stepped by `threads` threads (run i
// always by thread i % threads), which pays only with idle cores; MuJoCo runs are stepped in turn
// on the calling thread (their GL context belongs to one thread, and llvmpipe already renders
// each frame on its own threads).
#include <algorithm>
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <memory>
#include <optional>
#include <thread>

#include "campaign/pose_sampler.h"
#include "loop/servo_session.h"
#include "plant/servo_plant.h"
#include "py_args.h"
#include "py_common.h"
#include "py_reset_options.h"
#include "robot/mujoco_handlers.h"

namespace pmvs::python {
namespace {

// The threads that step the runs, made once and kept for the VectorSession's life: thread t
// (the caller is thread 0) always takes runs t, t + threads, ..., so that each run's memory stays
// with one thread. (Threads made anew at every step ran the same work 1.5 times slower in a
// process that had run a VectorSession before.)
class RunThreads {
 public:
  explicit RunThreads(int threads) : threads_(threads) {
    for (int t = 1; t < threads_; ++t) pool_.emplace_back([this, t] { Serve(t); });
  }
  ~RunThreads() {
    {
      std::lock_guard<std::mutex> lock(m_);
      stop_ = true;
    }
    wake_.notify_all();
    for (std::thread& th : pool_) th.join();
  }
  RunThreads(const RunThreads&) = delete;
  RunThreads& operator=(const RunThreads&) = delete;

  // f(i) for i in [0, n), run i on thread i % threads; the first exception is rethrown here.
  void ForEachRun(int n, const std::function<void(int)>& f) {
    std::vector<std::exception_ptr> errors(n);
    {
      std::lock_guard<std::mutex> lock(m_);
      n_ = n, f_ = &f, errors_ = &errors, pending_ = threads_ - 1;
      ++generation_;
    }
    wake_.notify_all();
    Work(0, n, f, errors);
    std::unique_lock<std::mutex> lock(m_);
    done_.wait(lock, [this] { return pending_ == 0; });
    f_ = nullptr;
    lock.unlock();
    for (const std::exception_ptr& e : errors) {
      if (e) std::rethrow_exception(e);
    }
  }

 private:
  void Work(int t, int n, const std::function<void(int)>& f,
            std::vector<std::exception_ptr>& errors) {
    for (int i = t; i < n; i += threads_) {
      try {
        f(i);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  }
  void Serve(int t) {
    long seen = 0;
    while (true) {
      std::unique_lock<std::mutex> lock(m_);
      wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
      const int n = n_;
      const std::function<void(int)>& f = *f_;
      std::vector<std::exception_ptr>& errors = *errors_;
      lock.unlock();
      Work(t, n, f, errors);
      lock.lock();
      if (--pending_ == 0) done_.notify_one();
    }
  }

  int threads_;
  std::vector<std::thread> pool_;
  std::mutex m_;
  std::condition_variable wake_, done_;
  bool stop_ = false;
  long generation_ = 0;
  int n_ = 0, pending_ = 0;
  const std::function<void(int)>* f_ = nullptr;
  std::vector<std::exception_ptr>* errors_ = nullptr;
};

class VectorSession {
 public:
  VectorSession(const py::object& n, const py::object& scenario, const py::object& set,
                const py::object& initial_sampler, const py::object& image_dtype,
                const py::object& threads)
      : n_(static_cast<int>(IntArg(n, "n", 1, 4096))),
        base_(LoadScenarioArg(scenario, SetsArg(set, "set"))) {
    const std::string dtype = StrArg(image_dtype, "image_dtype");
    if (dtype != "float32" && dtype != "uint8") {
      throw py::value_error("image_dtype: must be float32 or uint8, got '" + dtype + "'");
    }
    bytes_ = dtype == "uint8";
    threads_ = static_cast<int>(IntArg(threads, "threads", 1, n_));
    if (!PlantFor(base_.robot.model).threads) threads_ = 1;
    pool_ = std::make_unique<RunThreads>(threads_);
    if (auto c = SamplerArg(initial_sampler, "initial_sampler")) {
      for (int i = 0; i < n_; ++i) {
        campaign::SamplerConfig ci = *c;
        samplers_.emplace_back(ci);
        samplers_.back().Seed(c->seed + i);
      }
    }
    runs_.resize(n_);
    opt_.progress = false;
    opt_.write_frames = false;
    opt_.handle_signals = false;
    opt_.write_files = false;  // nothing written; each run's log in memory
  }

  VectorSession(const VectorSession&) = delete;
  VectorSession& operator=(const VectorSession&) = delete;
  ~VectorSession() {
    try {
      Close();
    } catch (...) {
    }
  }

  // Run i's next scenario: the sensor seed and the sampler's next pose.
  Scenario Next(int i, const std::optional<std::uint64_t>& seed) {
    Scenario sc = base_;
    if (seed) sc.perturbations.sensor.seed = *seed + i;
    if (!samplers_.empty()) {
      if (seed) samplers_[i].Seed(*seed + i);
      const campaign::PoseSample& p = samplers_[i].Next();
      sc.initial.translation_m = p.dT;
      sc.initial.rotation_deg = p.dR;
    }
    return sc;
  }

  py::tuple Reset(const py::object& seed_arg) {
    std::optional<std::uint64_t> seed;
    if (!seed_arg.is_none()) seed = IntArg(seed_arg, "seed", 0, INT64_MAX - 4096);
    std::vector<Scenario> next;
    for (int i = 0; i < n_; ++i) next.push_back(Next(i, seed));
    const ScopedMujocoHandlers mujoco_handlers;
    {
      py::gil_scoped_release nogil;
      try {
        pool_->ForEachRun(n_, [&](int i) {
          if (runs_[i]) runs_[i]->Reset(next[i], opt_);
          else runs_[i] = std::make_unique<ServoSession>(next[i], opt_);
        });
      } catch (...) {
        for (auto& r : runs_) r.reset();
        throw;
      }
    }
    return py::make_tuple(Observations(), Infos(std::vector<const RunResult*>(n_, nullptr)));
  }

  py::tuple Step(const py::object& actions) {
    if (!runs_[0]) throw std::runtime_error("pmvs.VectorSession.step: call reset() first");
    const py::array a = py::module_::import("numpy").attr("asarray")(actions, "float64");
    if (a.ndim() != 2 || a.shape(0) != n_ || a.shape(1) != 6) {
      std::string shape = "(";
      for (py::ssize_t i = 0; i < a.ndim(); ++i) shape += (i ? ", " : "") + std::to_string(a.shape(i));
      throw py::value_error("actions: must be " + std::to_string(n_) +
                            " camera twists, shape (" + std::to_string(n_) + ", 6), got shape " +
                            shape + (a.ndim() == 1 ? ",)" : ")"));
    }
    const auto v = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
    const double* pv = v.data();
    py::array_t<double> reward(n_);
    py::array_t<bool> terminated(n_), truncated(n_);
    std::vector<RunResult> ended(n_);
    std::vector<const RunResult*> finals(n_, nullptr);
    double* pr = reward.mutable_data();
    bool* pterm = terminated.mutable_data();
    bool* ptrunc = truncated.mutable_data();
    // The images are the bulk of an observation: each thread converts its own runs' images into
    // the array allocated here (the camera's size does not change), without the GIL.
    py::array image = ImageArray();
    void* pimage = image.mutable_data();
    const ScopedMujocoHandlers mujoco_handlers;
    {
      py::gil_scoped_release nogil;
      // Each run on its thread: its step, its verdict, its reset when it ended, its image.
      pool_->ForEachRun(n_, [&](int i) {
        ServoSession& s = *runs_[i];
        s.Step(Eigen::Map<const Vector6d>(pv + 6 * i));
        pr[i] = -s.command().error_norm;
        ptrunc[i] = s.done() && s.truncated();
        pterm[i] = s.done() && !s.truncated();
        if (s.done()) {
          ended[i] = s.Finish();
          finals[i] = &ended[i];
          s.Reset(Next(i, std::nullopt), opt_);  // run i's own sampler alone
        }
        WriteImage(pimage, i);
      });
    }
    return py::make_tuple(Observations(&image), reward, terminated, truncated, Infos(finals));
  }

  void Close() {
    for (auto& r : runs_) {
      if (r) r->Finish();
      r.reset();
    }
  }

  int n() const { return n_; }
  int threads() const { return threads_; }

 private:
  // n x H x W, float32 or uint8 (image_dtype), at the camera's size.
  py::array ImageArray() const {
    const py::ssize_t h = base_.camera.height, w = base_.camera.width;
    return bytes_ ? py::array(py::array_t<std::uint8_t>({py::ssize_t(n_), h, w}))
                  : py::array(py::array_t<float>({py::ssize_t(n_), h, w}));
  }
  // Run i's image into slot i of ImageArray's data; needs no GIL.
  void WriteImage(void* data, int i) const {
    const GrayImage& g = runs_[i]->image();
    const std::ptrdiff_t size = g.size();
    const float* q = g.data();
    if (bytes_) {
      auto* p = static_cast<std::uint8_t*>(data) + i * size;
      for (std::ptrdiff_t j = 0; j < size; ++j) {
        p[j] = static_cast<std::uint8_t>(std::lrint(std::clamp(q[j], 0.0f, 255.0f)));
      }
    } else {
      auto* p = static_cast<float*>(data) + i * size;
      for (std::ptrdiff_t j = 0; j < size; ++j) p[j] = q[j] * (1.0f / 255.0f);
    }
  }

  // The stacked observation; `filled`: the images, already written (Step), else written here.
  py::dict Observations(const py::array* filled = nullptr) const {
    const ServoCommand& c0 = runs_[0]->command();
    const py::ssize_t m = c0.s.size();
    const Eigen::MatrixXd L0 = runs_[0]->law().InteractionMatrix();
    py::dict obs;
    py::array image = filled ? *filled : ImageArray();
    if (!filled) {
      for (int i = 0; i < n_; ++i) WriteImage(image.mutable_data(), i);
    }
    py::array_t<double> s({py::ssize_t(n_), m}), e({py::ssize_t(n_), m});
    py::array_t<double> L({py::ssize_t(n_), py::ssize_t(L0.rows()), py::ssize_t(L0.cols())});
    py::array_t<double> k({py::ssize_t(n_), py::ssize_t(4)});
    for (int i = 0; i < n_; ++i) {
      const ServoSession& r = *runs_[i];
      const ServoCommand& c = r.command();
      for (py::ssize_t j = 0; j < m && j < c.s.size(); ++j) {
        s.mutable_data()[i * m + j] = c.s[j];
        e.mutable_data()[i * m + j] = j < c.e.size() ? c.e[j] : NAN;
      }
      const Eigen::MatrixXd Li = r.law().InteractionMatrix();
      for (Eigen::Index a = 0; a < L0.rows(); ++a) {
        for (Eigen::Index b = 0; b < L0.cols(); ++b) {
          L.mutable_data()[(i * L0.rows() + a) * L0.cols() + b] =
              a < Li.rows() && b < Li.cols() ? Li(a, b) : NAN;
        }
      }
      const Intrinsics& ki = r.intrinsics();
      double* pk = k.mutable_data() + 4 * i;
      pk[0] = ki.fx, pk[1] = ki.fy, pk[2] = ki.cx, pk[3] = ki.cy;
    }
    obs["image"] = image;
    obs["k"] = k;
    obs["s"] = s;
    obs["error"] = e;
    obs["L"] = L;
    return obs;
  }

  py::dict Infos(const std::vector<const RunResult*>& finals) const {
    py::array_t<int> iteration(n_);
    py::array_t<double> t(n_), r(n_), error_norm(n_), command({py::ssize_t(n_), py::ssize_t(6)});
    py::list law_status, final_status;
    py::array_t<bool> final_success(n_);
    for (int i = 0; i < n_; ++i) {
      const ServoSession& s = *runs_[i];
      iteration.mutable_data()[i] = s.iteration();
      const PoseError pe = s.pose_error();
      t.mutable_data()[i] = pe.translation_norm_mm();
      r.mutable_data()[i] = pe.rotation_norm_deg();
      error_norm.mutable_data()[i] = s.command().error_norm;
      for (int j = 0; j < 6; ++j) command.mutable_data()[6 * i + j] = s.command().v[j];
      law_status.append(LawStatusName(s.command().status));
      const RunResult* f = finals[i];
      final_status.append(f ? f->summary["status"].get<std::string>() : std::string());
      final_success.mutable_data()[i] = f && f->success;
    }
    py::dict info;
    info["iteration"] = iteration;
    info["translation_norm_mm"] = t;
    info["rotation_norm_deg"] = r;
    info["error_norm"] = error_norm;
    info["command"] = command;
    info["law_status"] = law_status;
    info["final_status"] = final_status;
    info["final_success"] = final_success;
    return info;
  }

  int n_;
  Scenario base_;
  bool bytes_ = false;
  int threads_ = 1;
  std::vector<campaign::PoseSampler> samplers_;
  RunOptions opt_;
  std::vector<std::unique_ptr<ServoSession>> runs_;
  std::unique_ptr<RunThreads> pool_;  // after runs_: its threads end before the runs are freed
};

}  // namespace

void BindVectorSession(py::module_& m) {
  py::class_<VectorSession>(m, "VectorSession",
                            "n runs of one scenario stepped together in C++ (docs/python.md, "
                            "\"Training\")")
      .def(py::init<const py::object&, const py::object&, const py::object&, const py::object&,
                    const py::object&, const py::object&>(),
           py::arg("n"), py::arg("scenario") = py::none(), py::arg("set") = py::list(),
           py::arg("initial_sampler") = py::none(), py::arg("image_dtype") = "float32",
           py::arg("threads") = 1)
      .def("reset", &VectorSession::Reset, py::arg("seed") = py::none(),
           "(obs, infos): every run anew; run i's seed is seed + i (sensor noise, sampler).")
      .def("step", &VectorSession::Step, py::arg("actions"),
           "(obs, reward, terminated, truncated, infos) for actions of shape (n, 6); a run that "
           "ends is reset at once: its obs is its next run's frame 0, infos['final_status'] its "
           "ended run's status.")
      .def("close", &VectorSession::Close, "End every run and free the worlds.")
      .def_property_readonly("n", &VectorSession::n)
      .def_property_readonly("threads", &VectorSession::threads,
                             "threads stepping the runs (1 for MuJoCo runs)")
      .def("__enter__", [](VectorSession& s) -> VectorSession& { return s; })
      .def("__exit__", [](VectorSession& s, py::args) { s.Close(); });
}

}  // namespace pmvs::python
