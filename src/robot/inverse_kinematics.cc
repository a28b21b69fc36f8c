#include "robot/inverse_kinematics.h"

#include <sstream>
#include <string>

#include <Eigen/SVD>

#include "core/error.h"
#include "core/pose.h"
#include "robot/camera_pose.h"
#include "robot/jacobian_mapping.h"

namespace pmvs {
namespace {

// Clamps the limited joints into range; returns the name of one that was clamped, or "".
std::string ClampToLimits(const mjModel* m, mjData* d) {
  std::string clamped;
  for (int j = 0; j < m->njnt; ++j) {
    if (!m->jnt_limited[j]) continue;
    mjtNum& q = d->qpos[m->jnt_qposadr[j]];
    const mjtNum lo = m->jnt_range[2 * j], hi = m->jnt_range[2 * j + 1];
    if (q < lo || q > hi) {
      q = q < lo ? lo : hi;
      const char* name = mj_id2name(m, mjOBJ_JOINT, j);
      clamped = name ? name : std::to_string(j);
    }
  }
  return clamped;
}

}  // namespace

IkResult PlaceCamera(const mjModel* m, mjData* d, int site_id, const Eigen::Isometry3d& world_T_camera,
                     const IkOptions& options) {
  IkResult result;
  std::string clamped;
  Eigen::VectorXd dq(m->nv);
  for (result.iterations = 0; result.iterations <= options.max_iterations; ++result.iterations) {
    mj_kinematics(m, d);
    mj_comPos(m, d);  // mj_jacSite measures offsets from subtree_com
    const Eigen::Isometry3d T = CameraPoseFromSite(d, site_id);
    Vector6d e;
    e << world_T_camera.translation() - T.translation(),
        ThetaU(world_T_camera.linear() * T.linear().transpose());  // world-frame rotation error
    result.position_error = e.head<3>().norm();
    result.rotation_error = e.tail<3>().norm();
    if (result.position_error < options.tolerance && result.rotation_error < options.tolerance) break;
    if (result.iterations == options.max_iterations) break;
    const auto J = SiteJacobian(m, d, site_id);
    dq = J.jacobiSvd(Eigen::ComputeThinU | Eigen::ComputeThinV).solve(e);
    const double biggest = dq.cwiseAbs().maxCoeff();
    if (biggest > options.max_step) dq *= options.max_step / biggest;
    mj_integratePos(m, d->qpos, dq.data(), 1.0);
    clamped = ClampToLimits(m, d);
  }
  mju_zero(d->qvel, m->nv);
  mj_forward(m, d);
  if (result.position_error > options.accept || result.rotation_error > options.accept) {
    const Eigen::Vector3d p = world_T_camera.translation();
    const Eigen::Vector3d r = AnglesXYZ(world_T_camera.linear()) * 180 / M_PI;
    std::ostringstream msg;
    msg << "camera pose unreachable: t = (" << p.transpose() << ") m, rxyz = (" << r.transpose()
        << ") deg; residual " << result.position_error << " m, " << result.rotation_error << " rad";
    if (!clamped.empty()) msg << "; joint '" << clamped << "' at its limit";
    throw InputError(msg.str());
  }
  return result;
}

}  // namespace pmvs
