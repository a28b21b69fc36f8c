#include "core/plane_warp.h"

#include <cmath>

namespace pmvs {

float SampleBilinear(const GrayImage& t, double u, double v, float background) {
  const double fu = std::floor(u), fv = std::floor(v);
  const int u0 = static_cast<int>(fu), v0 = static_cast<int>(fv);
  const double a = u - fu, b = v - fv;
  auto at = [&](int uu, int vv) -> double {
    if (uu < 0 || vv < 0 || uu >= t.cols() || vv >= t.rows()) return background;
    return t(vv, uu);
  };
  return static_cast<float>((1 - a) * (1 - b) * at(u0, v0) + a * (1 - b) * at(u0 + 1, v0) +
                            (1 - a) * b * at(u0, v0 + 1) + a * b * at(u0 + 1, v0 + 1));
}

Plane PlaneFromPose(const Eigen::Isometry3d& c_T_o) {
  const Eigen::Vector3d n = c_T_o.linear().col(2);
  const double d = n.dot(c_T_o.translation());
  return {n.x() / d, n.y() / d, n.z() / d};
}

GrayImage WarpPlane(const GrayImage& texture, double texture_width_m,
                    const Eigen::Isometry3d& c_T_o, const Intrinsics& k,
                    const PlaneWarpOptions& opt) {
  const Plane plane = PlaneFromPose(c_T_o);
  const Eigen::Matrix3d Rt = c_T_o.linear().transpose();
  const Eigen::Vector3d t = c_T_o.translation();
  const double texel = texture_width_m / texture.cols();
  const int n = std::max(1, opt.supersample);
  GrayImage out(opt.height, opt.width);
  for (int v = 0; v < opt.height; ++v) {
    for (int u = 0; u < opt.width; ++u) {
      double sum = 0;
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
          const double x = k.x(u - 0.5 + (j + 0.5) / n), y = k.y(v - 0.5 + (i + 0.5) / n);
          const double zi = plane.InverseDepth(x, y);
          if (!(zi > 0)) {  // the ray misses the plane (behind the camera)
            sum += opt.background;
            continue;
          }
          const Eigen::Vector3d P = Rt * (Eigen::Vector3d(x, y, 1) / zi - t);
          sum += SampleBilinear(texture, P.x() / texel + 0.5 * texture.cols() - 0.5,
                          P.y() / texel + 0.5 * texture.rows() - 0.5, opt.background);
        }
      }
      out(v, u) = static_cast<float>(sum / (n * n));
    }
  }
  return out;
}

}  // namespace pmvs
