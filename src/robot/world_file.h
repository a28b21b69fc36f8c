// Whether an MJCF file is a world (robot/world_scene.h, docs/3d_scenes.md "Any MJCF world")
// rather than a pmvs scene: it has no element named target_body, the target the scene loader
// rewrites. Without MuJoCo, for the plants that have none (the ray-cast plant refuses worlds).
#pragma once
#include <string>

namespace pmvs {

bool IsWorldText(const std::string& xml);
// The same for a file; false when it cannot be read (the loader reports that).
bool IsWorldFile(const std::string& path);

}  // namespace pmvs
