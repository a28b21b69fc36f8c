// What the files of the Python module share (docs/python.md): numpy arrays <-> images, JSON <->
// Python objects, scenarios from a path or a dict, and where the module and its pmvs executable
// are.
#pragma once
#include <pybind11/eigen.h>
#include <pybind11/eval.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/image.h"
#include "core/intrinsics.h"
#include "io/csv_log.h"
#include "scenario/scenario.h"

namespace pmvs::python {

namespace py = pybind11;

// An image argument: a 2-D numpy array, uint8 (intensities I/255) or float32 / float64 in [0, 1]
// (I as given), or an H x W x 3 uint8 colour image, made gray with BT.601 as `pmvs moments` does.
// A C-contiguous uint8 array is read in place (Gray8View: no copy); the others are copied to
// floats, as they are (one plain copy for float32). `scale` maps the values to I (1/255 for 8-bit
// values, 1 for [0, 1]).
struct ImageArg {
  bool is8 = false;
  const std::uint8_t* data8 = nullptr;  // when is8: the pixels, rows x cols
  Eigen::Index rows = 0, cols = 0;
  double scale = 1;
  GrayImage gray;   // otherwise: the pixels
  py::object keep;  // the array data8 points into
  Gray8View view8() const { return Gray8View(data8, rows, cols); }
};
// Throws InputError naming `what` for another dtype or shape, or an empty image.
ImageArg ToImage(const py::handle& array, const std::string& what);
// The image on the 0..255 scale as floats (a copy).
GrayImage GrayOf(const ImageArg& image);

// A 0..255 gray image as float32 in [0, 1], H x W; or as uint8 0..255, rounded to the nearest.
py::array_t<float> ToUnitArray(const GrayImage& image);
py::array_t<std::uint8_t> ToByteArray(const GrayImage& image);
// A depth image (metres, 0 where nothing is seen) as float32 H x W (a copy).
py::array_t<float> DepthArray(const DepthImage& depth);

// (A, B, C) of the plane 1/Z = A x + B y + C, from any sequence of three numbers.
Plane ToPlane(const py::handle& seq, const std::string& what);

// JSON to Python objects (dict, list, float, ...) and back.
py::object JsonToPy(const nlohmann::json& j);
nlohmann::json PyToJson(const py::handle& obj);

// A scenario from None (the built-in one), a path (str or os.PathLike) or a dict with the keys of
// scenarios/README.md; sets are the --set strings. Throws InputError as `pmvs run` does.
Scenario LoadScenarioArg(const py::handle& scenario, const std::vector<std::string>& sets);

// The folder holding this module's .so, and the pmvs executable the campaign's workers run
// (build/pmvs next to build/python/, or <prefix>/bin/pmvs once installed); "" when it is missing.
std::string ModuleFolder();
std::string PmvsExecutable();

// Saves SIGINT and SIGTERM's handlers (Python's) and puts them back when it goes out of scope: a
// run installs its own (loop/interrupt.h), so Ctrl-C during pmvs.run stops the run with status
// interrupted, and afterwards raises KeyboardInterrupt again.
class SignalGuard {
 public:
  SignalGuard();
  ~SignalGuard();
  SignalGuard(const SignalGuard&) = delete;
  SignalGuard& operator=(const SignalGuard&) = delete;

 private:
  struct Saved;
  Saved* saved_;
};

void BindMath(py::module_& m);      // py_math.cc: Intrinsics, moments, features, luminance
void BindRun(py::module_& m);       // py_run.cc: render, run
void BindLaws(py::module_& m);      // py_law.cc: ServoLaw, Frame, Command, register_law
void BindCampaign(py::module_& m);  // py_campaign.cc: campaign
void BindSession(py::module_& m);   // py_session.cc: Session
void BindVectorSession(py::module_& m);  // py_vector_session.cc: VectorSession
void BindGym(py::module_& m);       // py_gym.cc: the submodule pmvs.gym (servo_env.py)

// log.csv's columns (RunResult::log) as {column: numpy array}: float64, or str for text columns.
py::dict LogArrays(const std::vector<CsvLog::TableColumn>& table);

// Intrinsics from a pmvs.Intrinsics, or from the keyword shorthand fx=, fy=, cx=, cy= (all four);
// `what` names the call in the error.
Intrinsics IntrinsicsArg(const py::object& k, const py::object& fx, const py::object& fy,
                         const py::object& cx, const py::object& cy, const std::string& what);

}  // namespace pmvs::python
