// MuJoCo's error and warning callbacks, mju_user_error and mju_user_warning (mujoco.h). MuJoCo
// 2.2.2's defaults write MUJOCO_LOG.TXT into the working folder and print to stdout; its error
// handler then waits for Enter and ends the process, a Python interpreter included. pmvs's:
//   error    throws MujocoError with MuJoCo's message. mju_error must not return; the exception
//            unwinds through MuJoCo's C frames, which carry unwind tables (.eh_frame) in Debian's
//            libmujoco, and the caller's RAII objects release what the failed call held. The
//            mjData of the failed call is left inconsistent (its stack in use): callers discard it.
//   warning  one line on stderr, "pmvs: MuJoCo warning: <message>"; MuJoCo raises each kind of
//            warning once per mjData and also counts it in mjData.warning.
#pragma once
#include <stdexcept>
#include <string>

namespace pmvs {

// A MuJoCo error (mju_error) raised inside a MuJoCo call: what() is "MuJoCo error: <message>".
class MujocoError : public std::runtime_error {
 public:
  explicit MujocoError(const std::string& message)
      : std::runtime_error("MuJoCo error: " + message) {}
};

// pmvs's handlers are installed while at least one of these exists (in any thread: the handlers
// are process-wide): the first saves the ones it finds (another library's in the same process, or
// MuJoCo's defaults), the last puts them back.
class ScopedMujocoHandlers {
 public:
  ScopedMujocoHandlers();
  ~ScopedMujocoHandlers();
  ScopedMujocoHandlers(const ScopedMujocoHandlers&) = delete;
  ScopedMujocoHandlers& operator=(const ScopedMujocoHandlers&) = delete;
};

}  // namespace pmvs
