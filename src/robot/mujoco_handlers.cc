#include "robot/mujoco_handlers.h"

#include <mujoco/mujoco.h>

#include <cstdio>
#include <mutex>
#include <string>

#include "core/warning_capture.h"

namespace pmvs {
namespace {

std::mutex g_mutex;  // guards the three below
int g_scopes = 0;
void (*g_saved_error)(const char*) = nullptr;
void (*g_saved_warning)(const char*) = nullptr;

void OnMujocoError(const char* msg) { throw MujocoError(msg ? msg : ""); }

void OnMujocoWarning(const char* msg) {
  std::string line = msg ? msg : "";
  for (char& c : line) if (c == '\n' || c == '\r') c = ' ';
  std::fprintf(stderr, "pmvs: MuJoCo warning: %s\n", line.c_str());
  WarningCapture::Keep(line);  // for the caller that waits for it (core/warning_capture.h)
}

}  // namespace

ScopedMujocoHandlers::ScopedMujocoHandlers() {
  const std::lock_guard<std::mutex> lock(g_mutex);
  if (g_scopes++ == 0) {
    g_saved_error = mju_user_error;
    g_saved_warning = mju_user_warning;
    mju_user_error = &OnMujocoError;
    mju_user_warning = &OnMujocoWarning;
  }
}

ScopedMujocoHandlers::~ScopedMujocoHandlers() {
  const std::lock_guard<std::mutex> lock(g_mutex);
  if (--g_scopes == 0) {
    mju_user_error = g_saved_error;
    mju_user_warning = g_saved_warning;
  }
}

}  // namespace pmvs
