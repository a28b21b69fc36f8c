#include "robot/jacobian_mapping.h"

#include <cmath>
#include <limits>

#include <Eigen/SVD>

#include "robot/camera_pose.h"

namespace pmvs {

Eigen::Matrix<double, 6, Eigen::Dynamic> SiteJacobian(const mjModel* m, const mjData* d,
                                                      int site_id) {
  Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor> jacp(3, m->nv), jacr(3, m->nv);
  mj_jacSite(m, d, jacp.data(), jacr.data(), site_id);
  Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, m->nv);
  J << jacp, jacr;
  return J;
}

JointVelocities MapCameraTwist(const mjModel* m, const mjData* d, int site_id, const Vector6d& v_c,
                               const MappingOptions& options) {
  JointVelocities out;
  out.qdot = Eigen::VectorXd::Zero(m->nv);
  out.at_limit.assign(m->nv, false);
  const auto J = SiteJacobian(m, d, site_id);
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd s = svd.singularValues();
  out.sigma_min = s(s.size() - 1);
  out.condition = out.sigma_min > 0 ? s(0) / out.sigma_min : std::numeric_limits<double>::infinity();
  if (!v_c.allFinite()) {
    out.non_finite_input = true;
    return out;
  }

  // The site has the camera's orientation in MuJoCo's convention; turn it into the CV frame.
  const Eigen::Matrix3d R = CameraPoseFromSite(d, site_id).linear();
  Vector6d v_world;
  v_world << R * v_c.head<3>(), R * v_c.tail<3>();

  if (out.sigma_min < options.sigma_threshold) {
    const double r = out.sigma_min / options.sigma_threshold;
    out.damping = std::sqrt(1 - r * r) * options.max_damping;
  }
  const double l2 = out.damping * out.damping;
  const Eigen::VectorXd ut_v = svd.matrixU().transpose() * v_world;
  Eigen::VectorXd weighted(s.size());
  for (int i = 0; i < s.size(); ++i) {
    weighted(i) = s(i) + l2 > 0 ? s(i) / (s(i) * s(i) + l2) * ut_v(i) : 0.0;
  }
  out.qdot = svd.matrixV() * weighted;

  // Position limits: a joint at a limit is never pushed further out.
  for (int j = 0; j < m->njnt; ++j) {
    if (!m->jnt_limited[j]) continue;
    const int dof = m->jnt_dofadr[j];
    const double q = d->qpos[m->jnt_qposadr[j]];
    const double lo = m->jnt_range[2 * j], hi = m->jnt_range[2 * j + 1];
    if ((q <= lo + options.limit_margin && out.qdot(dof) < 0) ||
        (q >= hi - options.limit_margin && out.qdot(dof) > 0)) {
      out.qdot(dof) = 0;
      out.at_limit[dof] = true;
      out.stopped_at_limit = true;
    }
  }
  // Velocity limits: one common factor keeps the direction of the joint motion.
  for (int a = 0; a < m->nu; ++a) {
    if (!m->actuator_ctrllimited[a] || m->actuator_trntype[a] != mjTRN_JOINT) continue;
    const int dof = m->jnt_dofadr[m->actuator_trnid[2 * a]];
    const double q = out.qdot(dof);
    const double bound = q > 0 ? m->actuator_ctrlrange[2 * a + 1] : -m->actuator_ctrlrange[2 * a];
    if (std::abs(q) > bound && bound >= 0) out.scale = std::min(out.scale, bound / std::abs(q));
  }
  out.qdot *= out.scale;
  if (!out.qdot.allFinite()) {  // cannot happen with finite J and v, but never output NaN
    out.qdot.setZero();
    out.non_finite_input = true;
  }
  return out;
}

}  // namespace pmvs
