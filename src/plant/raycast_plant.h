// The ray-cast plant (robot.model: raycast; plant/servo_plant.h): the scenario's textured target
// alone, ray-cast on the CPU by core/plane_raster.h (one trilinear mipmap sample per pixel, as
// MuJoCo samples its textures without MSAA, or camera.supersample^2 sub-samples; black around the
// target; camera.raster: reference renders with core/plane_warp.h's double-precision WarpPlane
// instead), seen by a pinhole camera with the
// intrinsics MuJoCo's camera would have (fy = (H/2) / tan(fovy/2), fx = fy, principal point
// ((W-1)/2, (H-1)/2)), and moved exactly by the twist as the free camera is (T <- T exp(v dt),
// saturated by robot.max_linear_speed and max_angular_speed). No MuJoCo model, no GL: for law
// screening, training and GL-free tests. It is an idealised renderer: the texture's BT.601 gray
// values as they are, no lights, shading, specular highlights or occluders, no MSAA; so world-side
// perturbations (lighting, material, occluders, static occlusion, joint-velocity saturation) are
// refused, and sensor, exposure, calibration and command-rate perturbations apply as on the other
// plants.
#pragma once
#include <memory>

#include "plant/servo_plant.h"

namespace pmvs {

std::unique_ptr<ServoPlant> MakeRaycastPlant(const Scenario& s);

}  // namespace pmvs
