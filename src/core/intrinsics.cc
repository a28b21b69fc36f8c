#include "core/intrinsics.h"

#include <cmath>
#include <string>

#include "core/error.h"

namespace pmvs {

Intrinsics PinholeFromFovy(int width, int height, double fovy_deg) {
  Intrinsics k;
  k.fy = 0.5 * height / std::tan(0.5 * fovy_deg * M_PI / 180.0);
  k.fx = k.fy;
  k.cx = 0.5 * (width - 1);
  k.cy = 0.5 * (height - 1);
  return k;
}

void ValidateIntrinsics(const Intrinsics& k) {
  auto bad = [](const char* name, double v) {
    throw InputError(std::string("intrinsics: ") + name + " = " + std::to_string(v) +
                     " is invalid (focal lengths must be positive and finite)");
  };
  if (!std::isfinite(k.fx) || k.fx <= 0) bad("fx", k.fx);
  if (!std::isfinite(k.fy) || k.fy <= 0) bad("fy", k.fy);
  if (!std::isfinite(k.cx)) bad("cx", k.cx);
  if (!std::isfinite(k.cy)) bad("cy", k.cy);
}

}  // namespace pmvs
