// servo.depth: which depth each interaction matrix takes (control/servo_law.h's table;
// docs/domain.md, "Depth").
#include "control/depth_model.h"
#include "control/servo_law.h"
#include "core/error.h"

namespace pmvs {

InverseDepth PlaneModelDepth(const Plane& model, const DepthImage* map, const char* which) {
  return model;
}

InverseDepth MeasuredDepth(const Plane& model, const DepthImage* map, const char* which) {
  if (map == nullptr) {
    throw MathError(std::string("servo.depth: the ") + which + " depth map was not rendered");
  }
  return InverseDepth(*map);
}

const std::vector<DepthModelInfo>& DepthModelRegistry() {
  static const std::vector<DepthModelInfo> registry = {
#define PMVS_DEPTH(name, desired, current, at_teach, per_frame, description) \
  {#name, &desired, &current, at_teach, per_frame, description},
#include "control/depth_list.inc"
#undef PMVS_DEPTH
  };
  return registry;
}

const DepthModelInfo& DepthModelOf(DepthMode mode) {
  const std::vector<DepthModelInfo>& r = DepthModelRegistry();
  const size_t i = static_cast<size_t>(mode);
  if (i >= r.size()) throw MathError("servo.depth: no depth model " + std::to_string(i));
  return r[i];
}

DepthNeeds DepthNeedsOf(DepthMode mode, Interaction interaction) {
  const DepthModelInfo& m = DepthModelOf(mode);
  DepthNeeds n;
  n.at_teach = m.map_at_teach && interaction != Interaction::kCurrent;
  n.per_frame = m.map_per_frame && interaction != Interaction::kDesired;
  return n;
}

InverseDepth DesiredImageDepth(DepthMode mode, const Plane& taught, const DepthImage* desired_map) {
  return DepthModelOf(mode).desired(taught, desired_map, "desired view's");
}

InverseDepth CurrentImageDepth(DepthMode mode, const Plane& taught, const ServoFrame& frame) {
  return DepthModelOf(mode).current(frame.true_plane ? *frame.true_plane : taught, frame.depth,
                                    "frame's");
}

}  // namespace pmvs
