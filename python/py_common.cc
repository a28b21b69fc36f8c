// Conversions between numpy / Python objects and pmvs's images, planes, JSON and scenarios.
#include "py_common.h"

#include <dlfcn.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <filesystem>

#include "core/error.h"

namespace pmvs::python {
namespace {

namespace fs = std::filesystem;

std::string Shape(const py::buffer_info& b) {
  std::string s = "(";
  for (size_t i = 0; i < b.shape.size(); ++i) s += (i ? ", " : "") + std::to_string(b.shape[i]);
  return s + (b.shape.size() == 1 ? ",)" : ")");
}

using GrayView = Eigen::Map<const GrayImage>;

// An H x W x 3 uint8 colour image to 0..255 luma (core/image.h RgbToGray, BT.601).
GrayImage FromRgb(const py::array& a) {
  const auto c = py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>::ensure(a);
  RgbImage rgb;
  rgb.height = static_cast<int>(c.shape(0));
  rgb.width = static_cast<int>(c.shape(1));
  rgb.data.resize(c.size());
  std::copy(c.data(), c.data() + c.size(), rgb.data.data());
  return RgbToGray(rgb);
}

}  // namespace

ImageArg ToImage(const py::handle& obj, const std::string& what) {
  if (!py::isinstance<py::array>(obj)) {
    throw InputError(what + ": must be a numpy array, got " +
                     std::string(py::str(py::type::of(obj).attr("__name__"))));
  }
  const py::array a = py::reinterpret_borrow<py::array>(obj);
  const py::buffer_info b = a.request();
  const py::dtype dt = a.dtype();
  const bool u8 = dt.is(py::dtype::of<std::uint8_t>());
  const bool rgb = u8 && a.ndim() == 3 && a.shape(2) == 3;
  if (a.ndim() != 2 && !rgb) {
    throw InputError(what + ": must be a 2-D gray image (or H x W x 3 uint8), got shape " +
                     Shape(b));
  }
  if (a.shape(0) == 0 || a.shape(1) == 0) throw InputError(what + ": the image is empty");
  ImageArg out;
  out.rows = a.shape(0);
  out.cols = a.shape(1);
  if (rgb) {
    out.gray = FromRgb(a);
    out.scale = 1.0 / 255;
  } else if (u8) {
    const auto c = py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>::ensure(a);
    out.is8 = true;
    out.scale = 1.0 / 255;
    out.keep = c;  // `a` itself when it is C-contiguous: no copy
    out.data8 = c.data();
  } else if (dt.is(py::dtype::of<float>())) {
    const auto c = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(a);
    out.gray = GrayView(c.data(), out.rows, out.cols);
  } else if (dt.is(py::dtype::of<double>())) {
    const auto c = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
    out.gray = Eigen::Map<const Eigen::Array<double, Eigen::Dynamic, Eigen::Dynamic,
                                              Eigen::RowMajor>>(c.data(), out.rows, out.cols)
                    .cast<float>();
  } else {
    throw InputError(what + ": dtype " + dt.attr("name").cast<std::string>() +
                     " is not one of uint8, float32, float64");
  }
  return out;
}

GrayImage GrayOf(const ImageArg& image) {
  if (image.is8) return image.view8().cast<float>();
  return image.gray * static_cast<float>(255 * image.scale);
}

py::array_t<float> ToUnitArray(const GrayImage& image) {
  py::array_t<float> a({image.rows(), image.cols()});
  float* p = a.mutable_data();
  const float* q = image.data();
  for (Eigen::Index i = 0; i < image.size(); ++i) p[i] = q[i] * (1.0f / 255.0f);
  return a;
}

py::array_t<float> DepthArray(const DepthImage& depth) {
  py::array_t<float> a({depth.rows(), depth.cols()});
  std::copy(depth.data(), depth.data() + depth.size(), a.mutable_data());
  return a;
}

py::array_t<std::uint8_t> ToByteArray(const GrayImage& image) {
  py::array_t<std::uint8_t> a({image.rows(), image.cols()});
  std::uint8_t* p = a.mutable_data();
  const float* q = image.data();
  for (Eigen::Index i = 0; i < image.size(); ++i) {
    p[i] = static_cast<std::uint8_t>(std::lrint(std::clamp(q[i], 0.0f, 255.0f)));
  }
  return a;
}

Plane ToPlane(const py::handle& seq, const std::string& what) {
  std::vector<double> v;
  try {
    v = seq.cast<std::vector<double>>();
  } catch (const py::cast_error&) {
    throw InputError(what + ": must be three numbers (A, B, C), got " + std::string(py::repr(seq)));
  }
  if (v.size() != 3) {
    throw InputError(what + ": must be three numbers (A, B, C), got " + std::to_string(v.size()));
  }
  for (double x : v) {
    if (!std::isfinite(x)) throw InputError(what + ": must be finite numbers");
  }
  return {v[0], v[1], v[2]};
}

py::object JsonToPy(const nlohmann::json& j) {
  return py::module_::import("json").attr("loads")(j.dump());
}

nlohmann::json PyToJson(const py::handle& obj) {
  // numpy values and arrays become numbers and lists (tolist()); anything else is an error.
  const py::object dflt = py::eval("lambda o: o.tolist() if hasattr(o, 'tolist') else str(o)");
  const std::string text = py::str(py::module_::import("json").attr("dumps")(
      obj, py::arg("indent") = 2, py::arg("default") = dflt));
  return nlohmann::json::parse(text);
}

Scenario LoadScenarioArg(const py::handle& scenario, const std::vector<std::string>& sets) {
  if (scenario.is_none()) return LoadDefaultScenario(sets);
  if (py::isinstance<py::dict>(scenario)) {
    // YAML reads JSON: the dict's text, one key per line, so errors name a line of it.
    return ParseScenario(PyToJson(scenario).dump(2), "<dict>", sets);
  }
  const py::object fspath = py::module_::import("os").attr("fspath");
  std::string path;
  try {
    path = fspath(scenario).cast<std::string>();
  } catch (const py::error_already_set&) {
    throw InputError("scenario: must be a path, a dict or None, got " +
                     std::string(py::str(py::type::of(scenario).attr("__name__"))));
  }
  return LoadScenario(path, sets);
}

std::string ModuleFolder() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&ModuleFolder), &info) == 0 || !info.dli_fname) return "";
  return fs::absolute(info.dli_fname).parent_path().string();
}

std::string PmvsExecutable() {
  const fs::path dir = ModuleFolder();
  // A build tree has its share-folder marker here (cmake/pmvs_install.cmake) and build/pmvs above.
  const bool build_tree = fs::exists(dir / "pmvs-share-dir");
  const fs::path exe = build_tree ? dir / ".." / "pmvs"
                                  : dir / PMVS_PYTHON_TO_PREFIX / "bin" / "pmvs";
  std::error_code ec;
  return fs::is_regular_file(exe, ec) ? exe.lexically_normal().string() : "";
}

struct SignalGuard::Saved {
  struct sigaction sigint {}, sigterm {};
};

SignalGuard::SignalGuard() : saved_(new Saved) {
  sigaction(SIGINT, nullptr, &saved_->sigint);
  sigaction(SIGTERM, nullptr, &saved_->sigterm);
}

SignalGuard::~SignalGuard() {
  sigaction(SIGINT, &saved_->sigint, nullptr);
  sigaction(SIGTERM, &saved_->sigterm, nullptr);
  delete saved_;
}

}  // namespace pmvs::python
