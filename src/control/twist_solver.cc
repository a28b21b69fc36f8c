#include "control/twist_solver.h"

#include <Eigen/SVD>
#include <cmath>

#include "control/moment_feature_law.h"
#include "control/servo_law.h"
#include "core/error.h"

namespace pmvs {

std::array<bool, 6> DofMask(const std::vector<std::string>& dof) {
  static const char* kNames[6] = {"vx", "vy", "vz", "wx", "wy", "wz"};
  std::array<bool, 6> mask{};
  for (const std::string& d : dof) {
    bool found = false;
    for (int i = 0; i < 6; ++i) {
      if (d == kNames[i]) mask[i] = found = true;
    }
    if (!found) throw InputError("servo.dof: unknown degree of freedom '" + d + "' (vx..wz)");
  }
  return mask;
}

double ServoGain(const AdaptiveGainConfig& g, double gain, double error_norm) {
  if (!g.enabled) return gain;
  const double span = g.at_zero - g.at_infinity;
  if (span <= 0) return g.at_infinity;
  return span * std::exp(-g.slope_at_zero * error_norm / span) + g.at_infinity;
}

double LawGain(const ServoLaw& law, const ServoConfig& c) {
  if (const std::optional<double> g = law.TimeConstantGain()) return *g;
  return c.adaptive_gain.enabled ? c.adaptive_gain.at_infinity
                                 : c.law_params.Get<MomentParams>().gain;
}

TwistSolution SolveTwist(const Eigen::MatrixXd& L, const Eigen::VectorXd& e,
                         const std::array<bool, 6>& mask, double lambda, double max_condition) {
  TwistSolution out;
  std::vector<int> cols;
  for (int i = 0; i < 6; ++i)
    if (mask[i]) cols.push_back(i);
  Eigen::MatrixXd Ls(L.rows(), cols.size());
  for (size_t j = 0; j < cols.size(); ++j) Ls.col(j) = L.col(cols[j]);
  if (!Ls.allFinite() || !e.allFinite() || cols.empty()) {
    out.singular = true;
    out.condition = INFINITY;
    return out;
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(Ls, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd& sv = svd.singularValues();
  const double smin = sv(sv.size() - 1);
  out.condition = smin > 0 ? sv(0) / smin : INFINITY;
  if (!(out.condition <= max_condition) || Ls.rows() < Ls.cols()) {
    out.singular = true;
    return out;
  }
  const Eigen::VectorXd vs = -lambda * svd.solve(e);
  for (size_t j = 0; j < cols.size(); ++j) out.v(cols[j]) = vs(j);
  return out;
}

}  // namespace pmvs
