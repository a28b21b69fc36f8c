// The checks that every law makes on a frame before and after its solve, written once: each sets
// the command's status and message (docs/stop_rules.md: the laws' own statuses end the run) and
// returns false when the frame gives no twist.
#pragma once
#include <Eigen/Core>
#include <string>

#include "control/servo_law.h"
#include "control/twist_solver.h"

namespace pmvs {

// target_lost when the photometric area m00 fell below fraction (servo.lost_m00_fraction) of the
// taught image's.
bool TargetVisible(double m00, double m00_star, double fraction, ServoCommand& out);
// non_finite when an entry of e or L is not finite; `what` names them ("features or
// interaction matrix").
bool AllFinite(const Eigen::VectorXd& e, const Eigen::MatrixXd& L, const std::string& what,
               ServoCommand& out);
// singular when the solve was (its condition is in the message); else the twist and condition.
bool AcceptTwist(const TwistSolution& sol, const std::string& what, ServoCommand& out);

}  // namespace pmvs
