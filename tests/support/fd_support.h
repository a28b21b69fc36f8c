// Central differences of features along the camera's six DOF, against an interaction matrix:
// the finite-difference checks of tests/math/direct_features_fd_test.cc and
// tests/unit/shape_fd_test.cc. Header-only, for the math tests too.
#pragma once
#include <algorithm>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/pose.h"

namespace pmvs::test {

// Column k: (value(P moved by +dt along DOF k) - value(P moved by -dt)) / (2 dt) (MoveCamera).
template <class F>
Eigen::MatrixXd FdColumns(const Eigen::Isometry3d& c_T_o, double dt, F value) {
  Eigen::MatrixXd fd;
  for (int k = 0; k < 6; ++k) {
    Vector6d v = Vector6d::Zero();
    v(k) = 1;
    const Eigen::VectorXd col =
        (value(MoveCamera(c_T_o, v, dt)) - value(MoveCamera(c_T_o, v, -dt))) / (2 * dt);
    if (k == 0) fd.resize(col.size(), 6);
    fd.col(k) = col;
  }
  return fd;
}

// Worst |fd - L| / |L's column| over the six columns.
inline double WorstColumnError(const Eigen::MatrixXd& fd, const Eigen::MatrixXd& L) {
  double worst = 0;
  for (int k = 0; k < 6; ++k) {
    worst = std::max(worst, (fd.col(k) - L.col(k)).cwiseAbs().maxCoeff() / L.col(k).norm());
  }
  return worst;
}

}  // namespace pmvs::test
