// The module's arguments read from Python objects by hand, so that a wrong one raises one line
// naming it (docs/python.md, "Errors"): TypeError for a wrong type ("frames: must be True or
// False, got str"), ValueError for a wrong value ("v: must be 6 numbers ..., got shape (2, 3)"),
// rather than pybind11's multi-line list of signatures.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/pose.h"
#include "py_common.h"

namespace pmvs::python {

// The name of an object's type, for the messages ("str", "NoneType", "numpy.ndarray").
std::string TypeName(const py::handle& obj);

// `set`: a list or tuple of "key.path=value" strings (the --set overrides).
std::vector<std::string> SetsArg(const py::handle& obj, const std::string& what);
// A flag: True or False (a numpy bool too).
bool BoolArg(const py::handle& obj, const std::string& what);
// An integer (not a bool) in [lo, hi].
long long IntArg(const py::handle& obj, const std::string& what, long long lo, long long hi);
// A folder or file: None (nullopt), a str or an os.PathLike.
std::optional<std::string> PathArg(const py::handle& obj, const std::string& what);
// A string.
std::string StrArg(const py::handle& obj, const std::string& what);
// A vector of n numbers (any length when n < 0): a sequence or a 1-D array; `meaning` says what
// they are in the message ("a camera twist of 6 numbers (vx vy vz wx wy wz)").
Eigen::VectorXd NumbersArg(const py::handle& obj, const std::string& what, int n,
                           const std::string& meaning);

}  // namespace pmvs::python
