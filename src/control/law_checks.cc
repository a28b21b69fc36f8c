#include "control/law_checks.h"

namespace pmvs {

bool TargetVisible(double m00, double m00_star, double fraction, ServoCommand& out) {
  if (m00 >= fraction * m00_star) return true;
  out.status = LawStatus::kTargetLost;
  out.message = "m00 = " + std::to_string(m00) + " < " + std::to_string(fraction) + " m00*";
  return false;
}

bool AllFinite(const Eigen::VectorXd& e, const Eigen::MatrixXd& L, const std::string& what,
               ServoCommand& out) {
  if (e.allFinite() && L.allFinite()) return true;
  out.status = LawStatus::kNonFinite;
  out.message = "non-finite " + what;
  return false;
}

bool AcceptTwist(const TwistSolution& sol, const std::string& what, ServoCommand& out) {
  out.condition = sol.condition;
  if (sol.singular) {
    out.status = LawStatus::kSingular;
    out.message = what + " singular (condition " + std::to_string(sol.condition) + ")";
    return false;
  }
  out.v = sol.v;
  return true;
}

}  // namespace pmvs
