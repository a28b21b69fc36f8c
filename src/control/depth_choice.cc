// servo.depth: which depth each interaction matrix takes (control/servo_law.h's table;
// docs/domain.md, "Depth").
#include "control/servo_law.h"
#include "core/error.h"

namespace pmvs {
namespace {

const DepthImage& Required(const DepthImage* map, const char* which) {
  if (map == nullptr) {
    throw MathError(std::string("servo.depth: the ") + which + " depth map was not rendered");
  }
  return *map;
}

}  // namespace

DepthNeeds DepthNeedsOf(DepthMode mode, Interaction interaction) {
  const bool measured_desired = mode == DepthMode::kDesired || mode == DepthMode::kMean;
  const bool measured_current = mode == DepthMode::kCurrent || mode == DepthMode::kMean;
  DepthNeeds n;
  n.at_teach = measured_desired && interaction != Interaction::kCurrent;
  n.per_frame = measured_current && interaction != Interaction::kDesired;
  return n;
}

InverseDepth DesiredImageDepth(DepthMode mode, const Plane& taught, const DepthImage* desired_map) {
  if (mode == DepthMode::kDesired || mode == DepthMode::kMean) {
    return InverseDepth(Required(desired_map, "desired view's"));
  }
  return taught;
}

InverseDepth CurrentImageDepth(DepthMode mode, const Plane& taught, const ServoFrame& frame) {
  if (mode == DepthMode::kCurrent || mode == DepthMode::kMean) {
    return InverseDepth(Required(frame.depth, "frame's"));
  }
  return frame.true_plane ? *frame.true_plane : taught;
}

}  // namespace pmvs
