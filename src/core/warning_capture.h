// Warnings kept for the code that raised them: while a WarningCapture exists, the warnings a
// library reports on this thread through KeepWarning are also kept in it (the innermost one).
// robot/mujoco_handlers.cc feeds MuJoCo's (while pmvs's handlers are installed), so that
// render/renderer.cc sees the one mjr_makeContext raises for a GL error.
#pragma once
#include <string>
#include <vector>

namespace pmvs {

class WarningCapture {
 public:
  WarningCapture() : outer_(Innermost()) { Innermost() = &warnings_; }
  ~WarningCapture() { Innermost() = outer_; }
  WarningCapture(const WarningCapture&) = delete;
  WarningCapture& operator=(const WarningCapture&) = delete;
  const std::vector<std::string>& warnings() const { return warnings_; }

  // Keeps `warning` in this thread's innermost capture, if there is one.
  static void Keep(const std::string& warning) {
    if (Innermost()) Innermost()->push_back(warning);
  }

 private:
  static std::vector<std::string>*& Innermost() {
    thread_local std::vector<std::string>* innermost = nullptr;
    return innermost;
  }
  std::vector<std::string> warnings_;
  std::vector<std::string>* outer_;
};

}  // namespace pmvs
