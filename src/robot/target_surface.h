// The textured target's surface, `target.shape` (docs/3d_scenes.md): the plane of the paper, or a
// surface with relief that the scene loader meshes in place of the plane's slab. Each shape is a
// map from a point (x, y) of the texture, in metres on the flat target (x right, y up, the target
// body's frame), to the point of the surface that carries it; the texture keeps its coordinates,
// so the image at the desired pose stays the texture seen from Z* (draped, not projected).
//   plane     z = 0
//   relief    z = A sin(2 pi x / w) sin(2 pi y / h): one period of bumps and hollows, peak A
//   fold      z = -|x| tan((180 deg - angle) / 2): two planes meeting at x = 0 (180 deg: the plane)
//   cylinder  the target bent about the y axis with radius R: (R sin(x/R), y, R (cos(x/R) - 1))
//   blocks    a 4 x 4 grid of flat cells at heights step * {0, 1, 2, 3} (a fixed pattern), joined
//             by vertical walls: depth discontinuities and self-occlusion
// z is out of the face, towards the camera at the desired pose.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace pmvs {

enum class TargetShapeKind { kPlane, kRelief, kFold, kCylinder, kBlocks };
const std::vector<std::pair<std::string, TargetShapeKind>>& TargetShapeNames();

struct TargetShape {
  TargetShapeKind kind = TargetShapeKind::kPlane;
  double amplitude_m = 0.04;  // relief: A
  double angle_deg = 150;     // fold: the angle between the two halves
  double radius_m = 0.3;      // cylinder: R
  double step_m = 0.02;       // blocks: the height step between levels
  int grid = 64;              // vertices per side of the smooth shapes' mesh
};

// The surface point carrying the texture point (x, y) of a w x h target.
Eigen::Vector3d SurfacePoint(const TargetShape& s, double w, double h, double x, double y);

// The signed distance (metres, along the surface's local normal, positive in front) of a point p
// of the target body's frame from the surface, for the smooth shapes and for blocks away from
// their walls: what a rendered depth map is checked against (tests/gl/target_shapes_test.cc).
double SurfaceOffset(const TargetShape& s, double w, double h, const Eigen::Vector3d& p);

// The target mesh's MJCF attributes for a shape other than the plane (which keeps the scene's
// 2 mm slab): a grid draped with the texture, each vertex with the surface's normal (the blocks:
// flat cells and vertical walls, each face with its own vertices).
struct TargetMeshText {
  std::string vertex, normal, texcoord, face;
  double min_z = 0;  // the lowest vertex: the scene's floor goes 3 mm below it
};
TargetMeshText TargetMesh(const TargetShape& s, double w, double h);

}  // namespace pmvs
