// A software renderer of a textured plane through a pinhole camera: the independent image source
// for finite-difference and ViSP checks of the math core (no MuJoCo, no GL). Like ViSP's
// vpImageSimulator, but with supersampling so that the checks are not dominated by aliasing.
//
// Target frame: origin at the texture's centre, x along texture columns, y along texture rows
// (downwards in the texture image), z = x cross y, pointing away from the camera that faces it.
// At c_T_o = (identity, (0, 0, Z)) the camera sees the texture upright, unmirrored.
#pragma once
#include <Eigen/Geometry>

#include "core/image.h"
#include "core/intrinsics.h"

namespace pmvs {

struct PlaneWarpOptions {
  int width = 320, height = 240;
  int supersample = 3;  // sub-samples per pixel side (box filter)
  float background = 0;
};

// Renders the texture (gray, any scale) of physical width texture_width_m seen from c_T_o.
GrayImage WarpPlane(const GrayImage& texture, double texture_width_m,
                    const Eigen::Isometry3d& c_T_o, const Intrinsics& k,
                    const PlaneWarpOptions& opt);

// The texture's bilinear sample at (u, v), in texels (column, row; (0, 0) the first texel's
// centre), `background` beyond its edges.
float SampleBilinear(const GrayImage& t, double u, double v, float background);

// The plane of the target (its z = 0) in the camera frame: 1/Z = A x + B y + C (eq. 11).
Plane PlaneFromPose(const Eigen::Isometry3d& c_T_o);

}  // namespace pmvs
