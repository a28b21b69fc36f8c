// Servo laws written in Python (docs/python.md): pmvs.ServoLaw, pmvs.Frame, pmvs.Command and
// pmvs.register_law. A registered class becomes a runtime law (control/servo_law.h): each run makes
// one instance and steps it behind the same ServoLaw seam as the C++ laws, taking the GIL only
// inside each call (the run itself releases it). Whatever the Python code raises (in the class's
// constructor, feature_names, teach or step), or a step that returns no pmvs.Command with a
// 6-vector twist, ends the run with status law_error and the exception's type and text as its
// message; it never escapes into the loop.
#include <memory>
#include <set>

#include "control/law_variants.h"
#include "control/servo_law.h"
#include "core/error.h"
#include "py_args.h"
#include "py_common.h"
#include "schema/json_fields.h"

namespace pmvs::python {
namespace {

// The base class of Python laws: no state of its own (py::dynamic_attr holds the law's).
struct LawBase {};

struct Command {
  Eigen::VectorXd v, error, s, s_star;
  double m00 = 0, condition = 0;
  bool error_jump = false;  // ServoCommand::error_jump: |error| is not comparable with the last
};

// What step() sees. The image is made (float32 in [0, 1]) when the law first reads it, so a law
// that does not pays nothing; it is valid while step() runs.
struct Frame {
  const GrayImage* source = nullptr;
  py::object image;
  Intrinsics k;
  int iteration = 0;
  double t = 0;
  py::object true_plane = py::none();
};

py::object FrameImage(Frame& f) {
  if (!f.image) {
    if (!f.source) throw std::runtime_error("pmvs.Frame.image: read after step() returned");
    f.image = ToUnitArray(*f.source);
  }
  return f.image;
}

// "step raised ZeroDivisionError: division by zero": one line.
std::string Describe(const py::error_already_set& e, const char* where) {
  std::string what = std::string(py::str(e.type().attr("__name__")));
  const std::string text = py::str(e.value());
  if (!text.empty()) what += ": " + text;
  for (char& c : what) if (c == '\n' || c == '\r') c = ' ';
  return std::string(where) + " raised " + what;
}

class PythonLaw : public ServoLaw {
 public:
  PythonLaw(const py::object& cls, const ServoConfig& config) : config_(config) {
    py::gil_scoped_acquire gil;
    names_ = config.features;
    ServoConfig c = config;
    const py::object servo = JsonToPy(WriteJsonFields([&](FieldVisitor& v) { Fields(v, c); }));
    try {
      obj_ = cls();
      obj_.attr("servo") = servo;
      names_ = obj_.attr("feature_names")().cast<std::vector<std::string>>();
    } catch (py::error_already_set& e) {
      error_ = Describe(e, "the law's constructor or feature_names()");
    } catch (const py::cast_error&) {
      error_ = "feature_names() must return a list of str";
    }
  }
  ~PythonLaw() override {
    py::gil_scoped_acquire gil;
    obj_ = py::object();
  }

  void Teach(const GrayImage& desired, const Intrinsics& k, const TaughtDepth& depth) override {
    if (!error_.empty()) return;
    const Plane& plane = depth.plane;
    py::gil_scoped_acquire gil;
    try {
      obj_.attr("teach")(ToUnitArray(desired), k, py::make_tuple(plane.A, plane.B, plane.C));
    } catch (py::error_already_set& e) {
      error_ = Describe(e, "teach");
    }
  }

  ServoCommand Step(const ServoFrame& f) override {
    ServoCommand out;
    out.tolerance = config_.tolerance;  // the loop's rules (servo.tolerance)
    out.phase = "python";
    if (!error_.empty()) return Failed(out, error_);
    py::gil_scoped_acquire gil;
    auto frame = std::make_shared<Frame>();
    frame->source = f.image;
    frame->k = f.k;
    frame->iteration = f.iteration;
    frame->t = f.t;
    if (f.true_plane) frame->true_plane = py::make_tuple(f.true_plane->A, f.true_plane->B, f.true_plane->C);
    py::object r;
    try {
      r = obj_.attr("step")(frame);
    } catch (py::error_already_set& e) {
      frame->source = nullptr;
      return Failed(out, Describe(e, "step"));
    }
    frame->source = nullptr;
    return FromCommand(r, out);
  }

  std::vector<std::string> FeatureNames() const override { return names_; }

 private:
  ServoCommand Failed(ServoCommand& out, const std::string& message) {
    error_ = message;  // a failed law stays failed
    out.status = LawStatus::kError;
    out.message = message;
    out.v.setZero();
    return out;
  }

  ServoCommand FromCommand(const py::object& r, ServoCommand& out) {
    if (!py::isinstance<Command>(r)) {
      return Failed(out, "step returned " + std::string(py::str(py::type::of(r).attr("__name__"))) +
                             ", not a pmvs.Command");
    }
    const Command& c = r.cast<const Command&>();
    if (c.v.size() != 6) {
      return Failed(out, "step returned a twist of " + std::to_string(c.v.size()) +
                             " values, not 6 (vx, vy, vz, wx, wy, wz)");
    }
    out.v = c.v;
    out.e = c.error;
    out.s = c.s;
    out.s_star = c.s_star;
    out.error_norm = c.error.norm();
    out.m00 = c.m00;
    out.condition = c.condition;
    out.error_jump = c.error_jump;
    if (!out.e.allFinite()) {
      out.status = LawStatus::kNonFinite;
      out.message = "non-finite feature error from step";
    }
    return out;
  }

  ServoConfig config_;
  py::object obj_;
  std::vector<std::string> names_;
  std::string error_;  // set once the law failed: every later call reports it
};

// The names pmvs.register_law registered.
std::set<std::string>& RegisteredFromPython() {
  static std::set<std::string> names;
  return names;
}

void RegisterLaw(const py::object& name_arg, const py::object& cls) {
  const std::string name = StrArg(name_arg, "name");
  const py::object base = py::module_::import("pmvs").attr("ServoLaw");
  if (!py::isinstance<py::type>(cls) || !PyObject_IsSubclass(cls.ptr(), base.ptr())) {
    throw InputError("register_law: " + name + ": the law must be a subclass of pmvs.ServoLaw, got " +
                     std::string(py::repr(cls)));
  }
  // The factory holds the class: a reference taken and dropped with the GIL held, or left alone
  // once the interpreter is gone (the list's own destructor runs at exit, after Python's end).
  auto holder = std::shared_ptr<py::object>(new py::object(cls), [](py::object* o) {
    if (!Py_IsInitialized()) return;
    py::gil_scoped_acquire gil;
    delete o;
  });
  RegisterRuntimeLaw(name, [holder](const ServoConfig& c) -> std::unique_ptr<ServoLaw> {
    return std::make_unique<PythonLaw>(*holder, c);
  });
  RegisteredFromPython().insert(name);
}

// At the interpreter's exit (Python's atexit, before it finalizes): the Python laws go.
void UnregisterAll() {
  for (const std::string& name : RegisteredFromPython()) UnregisterRuntimeLaw(name);
  RegisteredFromPython().clear();
}

}  // namespace

void BindLaws(py::module_& m) {
  py::class_<LawBase>(m, "ServoLaw", py::dynamic_attr(),
                      "Base class of servo laws written in Python (docs/python.md).")
      .def(py::init<>())
      .def("feature_names",
           [](py::object self) { return self.attr("servo")["features"]; },
           "Names of the entries of Command.error (log.csv's e_* columns); default: "
           "servo.features.")
      .def("teach",
           [](py::object, py::object, py::object, py::object) {
             throw py::type_error("ServoLaw.teach(desired, k, plane) is not implemented");
           })
      .def("step", [](py::object, py::object) -> py::object {
        throw py::type_error("ServoLaw.step(frame) is not implemented");
      });
  py::class_<Frame, std::shared_ptr<Frame>>(m, "Frame", "What a Python law's step() sees.")
      .def_property_readonly("image", &FrameImage, "float32 H x W in [0, 1]")
      .def_readonly("k", &Frame::k)
      .def_readonly("iteration", &Frame::iteration)
      .def_readonly("t", &Frame::t)
      .def_readonly("true_plane", &Frame::true_plane, "(A, B, C) from the simulator");
  py::class_<Command>(m, "Command", "What a Python law's step() returns.")
      .def(py::init([](const py::object& v, const py::object& error, const py::object& s,
                       const py::object& s_star, const py::object& m00,
                       const py::object& condition, const py::object& error_jump) {
             const auto numbers = [](const py::object& x, const char* what) {
               return x.is_none() ? Eigen::VectorXd()
                                  : NumbersArg(x, what, -1, "a sequence of numbers or None");
             };
             const auto number = [](const py::object& x, const char* what) {
               return NumbersArg(py::make_tuple(x), what, 1, "a number")(0);
             };
             return Command{NumbersArg(v, "v", -1, "a camera twist (vx vy vz wx wy wz)"),
                            NumbersArg(error, "error", -1, "a sequence of numbers"),
                            numbers(s, "s"), numbers(s_star, "s_star"), number(m00, "m00"),
                            number(condition, "condition"), BoolArg(error_jump, "error_jump")};
           }),
           py::arg("v"), py::arg("error"), py::arg("s") = py::none(),
           py::arg("s_star") = py::none(), py::arg("m00") = 0.0, py::arg("condition") = 0.0,
           py::arg("error_jump") = false,
           "error_jump: |error| jumped at this frame (a feature changed branch), so the stop "
           "rules' windows restart here (docs/stop_rules.md)")
      .def_readonly("v", &Command::v)
      .def_readonly("error", &Command::error)
      .def_readonly("error_jump", &Command::error_jump);
  m.def("register_law", &RegisterLaw, py::arg("name"), py::arg("law"),
        "Makes servo.law: NAME run the pmvs.ServoLaw subclass LAW (one instance per run).");
  m.def("unregister_law",
        [](const py::object& name) { return UnregisterRuntimeLaw(StrArg(name, "name")); },
        py::arg("name"), "Removes a law that register_law added.");
  py::module_::import("atexit").attr("register")(py::cpp_function(&UnregisterAll));
  m.def("laws", &ServoLawNames, "Every law's name: the built-in ones, then the registered ones.");
  m.def(
      "law_variants",
      [] {
        py::list out;
        for (const LawVariant& v : LawVariants()) {
          py::dict d;
          d["name"] = v.name;
          d["law"] = v.law;
          d["sets"] = v.sets;
          d["description"] = v.description;
          out.append(d);
        }
        return out;
      },
      "The law variants, as `pmvs laws --json` lists them: every built-in law at its defaults, "
      "then the other names of the key its registry line names (pgm_fixed, dom_tchebichef, ...), "
      "each {name, law, sets, description}; `sets` go to run(..., set=...) or a campaign.");
}

}  // namespace pmvs::python
