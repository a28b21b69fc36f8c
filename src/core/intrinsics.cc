#include "core/intrinsics.h"

#include <cmath>
#include <string>

#include "core/error.h"

namespace pmvs {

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
