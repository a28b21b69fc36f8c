// `import pmvs`: the Python module (docs/python.md). pmvs's exceptions become Python's: input
// errors (InputError, MathError) a ValueError with the one-line message `pmvs` prints after
// "pmvs: error: "; a GL or simulator that cannot start (SetupError) a RuntimeError; a MuJoCo error
// raised inside a render, run or campaign (robot/mujoco_handlers.h) a RuntimeError with MuJoCo's
// message, after which the interpreter and the module go on.
#include "core/error.h"
#include "io/share_dir.h"
#include "robot/mujoco_handlers.h"
#include "py_common.h"

PYBIND11_MODULE(pmvs, m) {
  namespace py = pybind11;
  using namespace pmvs::python;
  m.doc() = "pmvs: photometric-moment visual servoing (moments, features, runs, servo laws)";
  // The module's folder stands for the executable's in finding the shipped files
  // (io/share_dir.h): build/python/pmvs-share-dir, or <prefix>/share/pmvs once installed.
  pmvs::SetShareDirAnchor(ModuleFolder(), PMVS_PYTHON_TO_PREFIX);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const pmvs::InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const pmvs::MathError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const pmvs::SetupError& e) {
      PyErr_SetString(PyExc_RuntimeError, (std::string("setup error: ") + e.what()).c_str());
    } catch (const pmvs::MujocoError& e) {
      PyErr_SetString(PyExc_RuntimeError, e.what());  // "MuJoCo error: <message>"
    }
  });
  BindMath(m);
  BindRun(m);
  BindLaws(m);
  BindCampaign(m);
  BindSession(m);
  BindVectorSession(m);
  BindGym(m);
}
