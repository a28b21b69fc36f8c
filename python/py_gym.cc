// pmvs.gym: the submodule of python/servo_env.py (ServoEnv, its spaces and stop-rule presets;
// docs/python.md, "Training"), whose source is compiled in (python/CMakeLists.txt) and run here
// with _pmvs, the module itself, in its namespace. `import pmvs.gym` finds it in sys.modules.
#include "py_common.h"

namespace pmvs::python {

void BindGym(py::module_& m) {
  static const char* const kSource =
#include "servo_env_source.inc"
      ;
  py::module_ gym = m.def_submodule("gym", "ServoEnv: a training environment over pmvs.Session");
  gym.attr("_pmvs") = m;
  const py::module_ builtins = py::module_::import("builtins");
  const py::object code = builtins.attr("compile")(kSource, "python/servo_env.py", "exec");
  builtins.attr("exec")(code, gym.attr("__dict__"));
  py::module_::import("sys").attr("modules")["pmvs.gym"] = gym;
}

}  // namespace pmvs::python
