#include "robot/target_surface.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace pmvs {
namespace {

// The blocks' level of cell (i, j), i along x, j along y: a fixed pattern of 0..3.
int BlockLevel(int i, int j) {
  static const int kLevels[4][4] = {{0, 2, 1, 3}, {1, 3, 0, 2}, {3, 0, 2, 1}, {2, 1, 3, 0}};
  return kLevels[std::clamp(i, 0, 3)][std::clamp(j, 0, 3)];
}

void Add(std::string* s, double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g ", v);
  *s += buf;
}

// A grid of (n + 1) x (n + 1) vertices over [x0, x1] x [y0, y1] at the points `point` gives,
// texture coordinates from (x, y), two triangles per cell facing +z.
template <class F>
void Grid(TargetMeshText* m, int* count, double w, double h, double x0, double x1, double y0,
          double y1, int n, F point) {
  const int first = *count;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const double x = x0 + (x1 - x0) * i / n, y = y0 + (y1 - y0) * j / n;
      const Eigen::Vector3d p = point(x, y);
      const double e = 1e-5;
      const Eigen::Vector3d nrm =
          (point(x + e, y) - point(x - e, y)).cross(point(x, y + e) - point(x, y - e)).normalized();
      for (int k = 0; k < 3; ++k) Add(&m->vertex, p(k));
      for (int k = 0; k < 3; ++k) Add(&m->normal, nrm(k));
      m->min_z = std::min(m->min_z, p.z());
      Add(&m->texcoord, x / w + 0.5);
      Add(&m->texcoord, 0.5 - y / h);
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = first + j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
      for (int v : {a, b, c, a, c, d}) Add(&m->face, v);
    }
  *count += (n + 1) * (n + 1);
}

// A vertical wall quad from (xa, ya) to (xb, yb) between heights za and zb, facing +normal.
void Wall(TargetMeshText* m, int* count, double w, double h, double xa, double ya, double xb,
          double yb, double za, double zb, bool flip) {
  const double p[4][3] = {{xa, ya, za}, {xb, yb, za}, {xb, yb, zb}, {xa, ya, zb}};
  // The default order faces (yb - ya, -(xb - xa), 0) (for zb > za).
  Eigen::Vector3d nrm(yb - ya, -(xb - xa), 0);
  nrm = (flip ? -1.0 : 1.0) * nrm.normalized();
  for (const auto& q : p) {
    for (int k = 0; k < 3; ++k) Add(&m->vertex, q[k]);
    for (int k = 0; k < 3; ++k) Add(&m->normal, nrm(k));
    Add(&m->texcoord, q[0] / w + 0.5);
    Add(&m->texcoord, 0.5 - q[1] / h);
  }
  const int a = *count;
  const int order[2][6] = {{0, 1, 2, 0, 2, 3}, {0, 2, 1, 0, 3, 2}};
  for (int k : order[flip ? 1 : 0]) Add(&m->face, a + k);
  *count += 4;
}

}  // namespace

const std::vector<std::pair<std::string, TargetShapeKind>>& TargetShapeNames() {
  static const std::vector<std::pair<std::string, TargetShapeKind>> names = {
      {"plane", TargetShapeKind::kPlane},
      {"relief", TargetShapeKind::kRelief},
      {"fold", TargetShapeKind::kFold},
      {"cylinder", TargetShapeKind::kCylinder},
      {"blocks", TargetShapeKind::kBlocks}};
  return names;
}

Eigen::Vector3d SurfacePoint(const TargetShape& s, double w, double h, double x, double y) {
  switch (s.kind) {
    case TargetShapeKind::kPlane:
      return {x, y, 0};
    case TargetShapeKind::kRelief:
      return {x, y, s.amplitude_m * std::sin(2 * M_PI * x / w) * std::sin(2 * M_PI * y / h)};
    case TargetShapeKind::kFold:
      return {x, y, -std::abs(x) * std::tan((M_PI - s.angle_deg * M_PI / 180) / 2)};
    case TargetShapeKind::kCylinder: {
      const double phi = x / s.radius_m;
      return {s.radius_m * std::sin(phi), y, s.radius_m * (std::cos(phi) - 1)};
    }
    case TargetShapeKind::kBlocks: {
      const int i = static_cast<int>(std::floor((x / w + 0.5) * 4));
      const int j = static_cast<int>(std::floor((y / h + 0.5) * 4));
      return {x, y, s.step_m * BlockLevel(i, j)};
    }
  }
  return {x, y, 0};
}

double SurfaceOffset(const TargetShape& s, double w, double h, const Eigen::Vector3d& p) {
  switch (s.kind) {
    case TargetShapeKind::kCylinder:
      return std::hypot(p.x(), p.z() + s.radius_m) - s.radius_m;
    case TargetShapeKind::kFold: {
      const double a = (M_PI - s.angle_deg * M_PI / 180) / 2;
      return (p.z() + std::abs(p.x()) * std::tan(a)) * std::cos(a);
    }
    default: {
      const Eigen::Vector3d q = SurfacePoint(s, w, h, p.x(), p.y());
      return p.z() - q.z();  // relief and blocks: vertical offset (relief slopes are gentle)
    }
  }
}

TargetMeshText TargetMesh(const TargetShape& s, double w, double h) {
  TargetMeshText m;  // the plane keeps scene_plane.xml's slab: the loader rewrites its vertices
  const double x = w / 2, y = h / 2;
  int count = 0;
  if (s.kind == TargetShapeKind::kBlocks) {
    const int n = 4;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double z = s.step_m * BlockLevel(i, j);
        Grid(&m, &count, w, h, -x + w * i / n, -x + w * (i + 1) / n, -y + h * j / n,
             -y + h * (j + 1) / n, 8, [&](double px, double py) { return Eigen::Vector3d(px, py, z); });
      }
    // Walls between neighbours at different levels, facing the lower one; and the outer walls
    // down to z = 0.
    for (int j = 0; j < n; ++j)
      for (int i = 0; i <= n; ++i) {
        const double zl = i > 0 ? s.step_m * BlockLevel(i - 1, j) : 0;
        const double zr = i < n ? s.step_m * BlockLevel(i, j) : 0;
        if (zl == zr) continue;
        const double xw = -x + w * i / n;
        Wall(&m, &count, w, h, xw, -y + h * j / n, xw, -y + h * (j + 1) / n, std::min(zl, zr),
             std::max(zl, zr), zl < zr);
      }
    for (int i = 0; i < n; ++i)
      for (int j = 0; j <= n; ++j) {
        const double zb = j > 0 ? s.step_m * BlockLevel(i, j - 1) : 0;
        const double zt = j < n ? s.step_m * BlockLevel(i, j) : 0;
        if (zb == zt) continue;
        const double yw = -y + h * j / n;
        Wall(&m, &count, w, h, -x + w * i / n, yw, -x + w * (i + 1) / n, yw, std::min(zb, zt),
             std::max(zb, zt), zb > zt);
      }
    return m;
  }
  Grid(&m, &count, w, h, -x, x, -y, y, s.grid,
       [&](double px, double py) { return SurfacePoint(s, w, h, px, py); });
  return m;
}

}  // namespace pmvs
