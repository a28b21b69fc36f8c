#include "py_args.h"

#include "core/error.h"

namespace pmvs::python {

std::string TypeName(const py::handle& obj) {
  const py::handle type = py::type::handle_of(obj);
  const std::string name = py::str(type.attr("__name__"));
  const std::string module = py::str(type.attr("__module__"));
  return module == "builtins" ? name : module + "." + name;
}

std::vector<std::string> SetsArg(const py::handle& obj, const std::string& what) {
  const std::string must = what + ": must be a list of \"key.path=value\" strings";
  if (!py::isinstance<py::list>(obj) && !py::isinstance<py::tuple>(obj)) {
    throw py::type_error(must + ", got " + TypeName(obj));
  }
  std::vector<std::string> out;
  for (const py::handle item : obj) {
    if (!py::isinstance<py::str>(item)) {
      throw py::type_error(must + ", got an item of type " + TypeName(item));
    }
    out.push_back(item.cast<std::string>());
  }
  return out;
}

bool BoolArg(const py::handle& obj, const std::string& what) {
  if (py::isinstance<py::bool_>(obj)) return obj.cast<bool>();
  if (TypeName(obj) == "numpy.bool_") return PyObject_IsTrue(obj.ptr()) == 1;
  throw py::type_error(what + ": must be True or False, got " + TypeName(obj));
}

long long IntArg(const py::handle& obj, const std::string& what, long long lo, long long hi) {
  const bool integer = py::isinstance<py::int_>(obj) ||
                       (py::hasattr(obj, "__index__") && !py::isinstance<py::float_>(obj));
  if (py::isinstance<py::bool_>(obj) || !integer) {
    throw py::type_error(what + ": must be an integer, got " + TypeName(obj));
  }
  long long v = 0;
  try {
    v = py::int_(obj.attr("__index__")()).cast<long long>();
  } catch (const py::cast_error&) {
    throw py::value_error(what + ": must be an integer in [" + std::to_string(lo) + ", " +
                          std::to_string(hi) + "], got " + std::string(py::str(obj)));
  }
  if (v < lo || v > hi) {
    throw py::value_error(what + ": must be an integer in [" + std::to_string(lo) + ", " +
                          std::to_string(hi) + "], got " + std::to_string(v));
  }
  return v;
}

std::optional<std::string> PathArg(const py::handle& obj, const std::string& what) {
  if (obj.is_none()) return std::nullopt;
  if (!py::isinstance<py::str>(obj) && !py::hasattr(obj, "__fspath__")) {
    throw py::type_error(what + ": must be a path (str or os.PathLike) or None, got " +
                         TypeName(obj));
  }
  const py::object p = py::module_::import("os").attr("fspath")(obj);
  if (!py::isinstance<py::str>(p)) {
    throw py::type_error(what + ": must be a path (str or os.PathLike) or None, got " +
                         TypeName(p));
  }
  return p.cast<std::string>();
}

std::string StrArg(const py::handle& obj, const std::string& what) {
  if (!py::isinstance<py::str>(obj)) throw py::type_error(what + ": must be a str, got " + TypeName(obj));
  return obj.cast<std::string>();
}

Eigen::VectorXd NumbersArg(const py::handle& obj, const std::string& what, int n,
                           const std::string& meaning) {
  const std::string must = what + ": must be " + meaning;
  if (py::isinstance<py::str>(obj) || py::isinstance<py::bytes>(obj) ||
      (!py::isinstance<py::array>(obj) && !py::isinstance<py::sequence>(obj))) {
    throw py::type_error(must + ", got " + TypeName(obj));
  }
  const py::object np = py::module_::import("numpy");
  py::array a;
  try {
    a = np.attr("asarray")(obj);
  } catch (const py::error_already_set&) {
    throw py::type_error(must + ", got " + TypeName(obj) + " that numpy cannot read");
  }
  const std::string kind = py::str(a.dtype().attr("kind"));
  if (kind.size() != 1 || std::string("biuf").find(kind) == std::string::npos) {
    throw py::type_error(must + ", got " + TypeName(obj) + " of dtype " +
                         std::string(py::str(a.dtype())));
  }
  if (a.ndim() != 1 || (n >= 0 && a.shape(0) != n)) {
    std::string shape = "(";
    for (py::ssize_t i = 0; i < a.ndim(); ++i) shape += (i ? ", " : "") + std::to_string(a.shape(i));
    shape += a.ndim() == 1 ? ",)" : ")";
    throw py::value_error(must + ", got shape " + shape);
  }
  const auto d = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
  return Eigen::Map<const Eigen::VectorXd>(d.data(), a.shape(0));
}

}  // namespace pmvs::python
