// A depth model of servo.depth (docs/domain.md, "Depth"): where the desired image's and the
// current image's interaction matrices take their depth. Each image has a plane model (the taught
// plane at Z* for the desired image, the simulator's plane of the true pose, else the taught one,
// for the current image) and, when the model reads it, its own depth map. The models are listed
// in control/depth_list.inc.
#pragma once
#include <string>
#include <vector>

#include "control/servo_config.h"
#include "core/image.h"
#include "core/intrinsics.h"
#include "core/inverse_depth.h"

namespace pmvs {

// The depth of one image's L from its plane model and its own map (null when not rendered).
// Throws MathError when the model needs the map and it is null.
using ImageDepthFn = InverseDepth (*)(const Plane& model, const DepthImage* map, const char* which);

struct DepthModelInfo {
  std::string name;
  ImageDepthFn desired, current;
  bool map_at_teach, map_per_frame;
  std::string description;
};

// The models of depth_list.inc; DepthMode is an index into it (DepthMode::kPlane, 0, first).
const std::vector<DepthModelInfo>& DepthModelRegistry();
const DepthModelInfo& DepthModelOf(DepthMode mode);

}  // namespace pmvs
