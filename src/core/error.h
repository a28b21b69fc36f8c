// Typed errors. Input errors (bad file, key, value) map to exit code 2; runtime faults of a servo
// run are not exceptions but statuses (see loop/run_status.h).
#pragma once
#include <stdexcept>
#include <string>

namespace pmvs {

// A bad input from the user: a file, a key, a value. The message is one line naming it.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
};

// A degenerate quantity inside the math (m00 = 0, a singular matrix) that callers must handle.
class MathError : public std::runtime_error {
 public:
  explicit MathError(const std::string& what) : std::runtime_error(what) {}
};

// The GL context or the simulator could not be set up.
class SetupError : public std::runtime_error {
 public:
  explicit SetupError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace pmvs
