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

DepthNeeds DepthNeedsOf(DepthMode mode) {
  DepthNeeds n;
  n.at_teach = mode == DepthMode::kDesired || mode == DepthMode::kMean;
  n.per_frame = mode == DepthMode::kCurrent || mode == DepthMode::kMean;
  return n;
}

InverseDepth DesiredImageDepth(DepthMode mode, const Plane& taught, const DepthImage* desired_map,
                               const ServoFrame* frame) {
  switch (mode) {
    case DepthMode::kPlane:
      return taught;
    case DepthMode::kDesired:
    case DepthMode::kMean:
      return InverseDepth(Required(desired_map, "desired view's"));
    case DepthMode::kCurrent:
      return InverseDepth(Required(frame ? frame->depth : nullptr, "frame's"));
  }
  return taught;
}

InverseDepth CurrentImageDepth(DepthMode mode, const Plane& taught, const DepthImage* desired_map,
                               const ServoFrame& frame) {
  switch (mode) {
    case DepthMode::kPlane:
      return frame.true_plane ? *frame.true_plane : taught;
    case DepthMode::kDesired:
      return InverseDepth(Required(desired_map, "desired view's"));
    case DepthMode::kCurrent:
    case DepthMode::kMean:
      return InverseDepth(Required(frame.depth, "frame's"));
  }
  return taught;
}

}  // namespace pmvs
