// A software renderer of the textured target draped on a shape of target.shape
// (robot/target_surface.h), with its exact depth: the independent image source for the
// finite-difference checks of the laws' interaction matrices on 3D structure, as
// core/plane_warp.h is for the plane. Each sub-sample's ray is intersected with the analytic
// surface (the plane and the fold's halves in closed form, the cylinder as a quadric, the relief
// by Newton's method from the base plane, the blocks as a height field of flat cells and
// vertical walls, the nearest of every cell top and wall the ray meets), and the texture sampled
// bilinearly at the texture point the surface carries there. The surface extends beyond the
// texture (the background, 0, is painted there; the blocks' edge cells go on at their level), so
// that the depth map has no jump at the texture's edge; the blocks' walls are its only depth
// edges. A wall carries the texture point above which it stands (a texel column, drawn down the
// wall). Header-only; used by tests/unit/shape_fd_test.cc.
#pragma once
#include <cmath>

#include <Eigen/Geometry>

#include "core/image.h"
#include "core/intrinsics.h"
#include "core/plane_warp.h"
#include "robot/target_surface.h"

namespace pmvs::test {

// The first intersection s > 0 of the body-frame ray P(s) = s a + b with the shape's surface
// (unbounded), and the texture point (x, y) it carries; false when there is none.
inline bool HitSurface(const TargetShape& sh, double w, double h, const Eigen::Vector3d& a,
                       const Eigen::Vector3d& b, double* s_out, double* tx, double* ty) {
  double s = -1;
  switch (sh.kind) {
    case TargetShapeKind::kPlane:
      s = -b.z() / a.z();
      break;
    case TargetShapeKind::kBlocks: {
      // The height of the cell under (x, y), the edge cells extended (SurfacePoint's clamp).
      auto height = [&](double x, double y) { return SurfacePoint(sh, w, h, x, y).z(); };
      auto take = [&](double si) {
        if (si > 0 && (s < 0 || si < s)) s = si;
      };
      for (int i = 0; i < 4; ++i)  // the cell tops, each within its cell (unbounded at the edge)
        for (int j = 0; j < 4; ++j) {
          const double x0 = i == 0 ? -1e9 : w * (i / 4.0 - 0.5), x1 = i == 3 ? 1e9 : w * ((i + 1) / 4.0 - 0.5);
          const double y0 = j == 0 ? -1e9 : h * (j / 4.0 - 0.5), y1 = j == 3 ? 1e9 : h * ((j + 1) / 4.0 - 0.5);
          const double z = height(0.5 * (std::max(x0, -w / 2) + std::min(x1, w / 2)),
                                  0.5 * (std::max(y0, -h / 2) + std::min(y1, h / 2)));
          const double si = (z - b.z()) / a.z();
          const Eigen::Vector3d P = si * a + b;
          if (P.x() >= x0 && P.x() < x1 && P.y() >= y0 && P.y() < y1) take(si);
        }
      // The walls on the 3 inner lines of each direction: where the ray crosses the line
      // between the lower and the higher of the two cells beside it.
      for (int axis = 0; axis < 2; ++axis)
        for (int k = 1; k < 4; ++k) {
          const double c = (axis == 0 ? w : h) * (k / 4.0 - 0.5);
          const double si = (c - b[axis]) / a[axis];
          const Eigen::Vector3d P = si * a + b;
          const double e = 1e-9 * (axis == 0 ? w : h);
          const double z0 = axis == 0 ? height(c - e, P.y()) : height(P.x(), c - e);
          const double z1 = axis == 0 ? height(c + e, P.y()) : height(P.x(), c + e);
          if (P.z() >= std::min(z0, z1) && P.z() <= std::max(z0, z1)) take(si);
        }
      break;
    }
    case TargetShapeKind::kRelief: {
      s = -b.z() / a.z();
      const double kx = 2 * M_PI / w, ky = 2 * M_PI / h, A = sh.amplitude_m;
      for (int i = 0; i < 50; ++i) {
        const Eigen::Vector3d P = s * a + b;
        const double g = P.z() - A * std::sin(kx * P.x()) * std::sin(ky * P.y());
        const double dg = a.z() - A * (kx * std::cos(kx * P.x()) * std::sin(ky * P.y()) * a.x() +
                                       ky * std::sin(kx * P.x()) * std::cos(ky * P.y()) * a.y());
        const double step = g / dg;
        s -= step;
        if (std::abs(step) < 1e-14) break;
      }
      break;
    }
    case TargetShapeKind::kFold: {
      const double t = std::tan((M_PI - sh.angle_deg * M_PI / 180) / 2);
      for (double side : {1.0, -1.0}) {  // z + side x tan = 0 on the half side x >= 0
        const double si = -(b.z() + side * b.x() * t) / (a.z() + side * a.x() * t);
        const Eigen::Vector3d P = si * a + b;
        if (si > 0 && side * P.x() >= 0 && (s < 0 || si < s)) s = si;
      }
      break;
    }
    case TargetShapeKind::kCylinder: {
      const double R = sh.radius_m;
      const double qa = a.x() * a.x() + a.z() * a.z();
      const double qb = 2 * (a.x() * b.x() + a.z() * (b.z() + R));
      const double qc = b.x() * b.x() + (b.z() + R) * (b.z() + R) - R * R;
      const double disc = qb * qb - 4 * qa * qc;
      if (disc < 0) return false;
      s = (-qb - std::sqrt(disc)) / (2 * qa);  // the near side
      break;
    }
  }
  if (!(s > 0)) return false;
  const Eigen::Vector3d P = s * a + b;
  *s_out = s;
  *tx = sh.kind == TargetShapeKind::kCylinder ? sh.radius_m * std::atan2(P.x(), P.z() + sh.radius_m)
                                              : P.x();
  *ty = P.y();
  return true;
}

// The texture (gray; its width texture_width_m, rows from the body's +y edge down) on the shape,
// seen from c_T_o (c_T_o: the CV target frame of core/plane_warp.h, x along the texture's
// columns, y down its rows, z into the target: the body frame is (x, -y, -z) of it), with
// supersample^2 sub-samples per pixel; *depth, when not null: Z at each pixel centre.
inline GrayImage WarpSurface(const GrayImage& texture, double texture_width_m,
                             const TargetShape& shape, const Eigen::Isometry3d& c_T_o,
                             const Intrinsics& k, int width, int height, int supersample,
                             DepthImage* depth = nullptr) {
  const double w = texture_width_m, h = texture_width_m * texture.rows() / texture.cols();
  const double texel = w / texture.cols();
  const Eigen::Matrix3d D = Eigen::Vector3d(1, -1, -1).asDiagonal();
  const Eigen::Matrix3d M = D * c_T_o.linear().transpose();
  const Eigen::Vector3d b = -M * c_T_o.translation();
  // The texel under the texture point (tx, ty) (y up, rows from the +y edge down).
  auto sample = [&](double tx, double ty) -> double {
    return SampleBilinear(texture, tx / texel + 0.5 * texture.cols() - 0.5,
                          -ty / texel + 0.5 * texture.rows() - 0.5, 0.0f);
  };
  const int n = std::max(1, supersample);
  GrayImage out(height, width);
  if (depth) depth->resize(height, width);
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      double sum = 0, s = 0, tx = 0, ty = 0;
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          const Eigen::Vector3d d(k.x(u - 0.5 + (j + 0.5) / n), k.y(v - 0.5 + (i + 0.5) / n), 1);
          if (HitSurface(shape, w, h, M * d, b, &s, &tx, &ty)) sum += sample(tx, ty);
        }
      out(v, u) = static_cast<float>(sum / (n * n));
      if (depth) {
        const Eigen::Vector3d d(k.x(u), k.y(v), 1);
        (*depth)(v, u) = HitSurface(shape, w, h, M * d, b, &s, &tx, &ty) ? static_cast<float>(s) : 0.0f;
      }
    }
  }
  return out;
}

}  // namespace pmvs::test
