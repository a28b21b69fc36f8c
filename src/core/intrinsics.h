// Pinhole intrinsics. Normalised coordinates x = (u - cx) / fx, y = (v - cy) / fy
// (docs/domain.md, "Frames").
#pragma once
#include <string>

namespace pmvs {

struct Intrinsics {
  double fx = 0, fy = 0, cx = 0, cy = 0;
  double x(double u) const { return (u - cx) / fx; }
  double y(double v) const { return (v - cy) / fy; }
  double u(double x) const { return cx + fx * x; }
  double v(double y) const { return cy + fy * y; }
  // Area of one pixel on the normalised image plane.
  double pixel_area() const { return 1.0 / (fx * fy); }
};

// The rendered camera's intrinsics: MuJoCo's pinhole of vertical field of view fovy_deg at
// width x height pixels (square pixels, the centre at ((W - 1) / 2, (H - 1) / 2)).
Intrinsics PinholeFromFovy(int width, int height, double fovy_deg);

// Throws InputError unless fx, fy are positive and all four are finite.
void ValidateIntrinsics(const Intrinsics& k);

// The plane 1/Z = A x + B y + C in the camera frame (eq. 11).
struct Plane {
  double A = 0, B = 0, C = 1;
  double InverseDepth(double x, double y) const { return A * x + B * y + C; }
};

}  // namespace pmvs
