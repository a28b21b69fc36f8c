// The step that the dense laws share (luminance_law.cc, pgm_law.cc): the Levenberg-Marquardt-like
// form of Collewet & Marchand (2011),
//   x = -lambda (H + mu diag(H))^-1 J^T e,  H = J^T J,
// on the columns of J that the dof mask selects (and any extra columns, such as the Gaussian
// mixture's spread); mu = 0 is Gauss-Newton.
#pragma once
#include <Eigen/Core>
#include <array>

#include "control/servo_law.h"
#include "core/image.h"
#include "core/intrinsics.h"
#include "core/pose.h"

namespace pmvs {

struct DenseStep {
  Eigen::VectorXd x;      // zero when singular
  double condition = 0;   // of H + mu diag(H)
  bool singular = false;  // condition above the limit or not finite
};

DenseStep SolveDenseStep(const Eigen::MatrixXd& H, const Eigen::VectorXd& Jte, double mu,
                         double lambda, double max_condition = 1e12);

// The rate (1/s) of the step's slowest mode near the goal: with e = J dp there, one frame of
// x dt moves the pose error by -lambda dt (H + mu diag(H))^-1 H dp, whose modes shrink at
// lambda nu / (nu + mu), nu the eigenvalues of D^-1/2 H D^-1/2, D = diag(H) (docs/stop_rules.md,
// "Each law's time constant"). The smallest nu gives the slowest; mu = 0 gives lambda.
double SlowestStepRate(const Eigen::MatrixXd& H, double mu, double lambda);

// Copies the step's condition into out; when the step is singular also the status kSingular and
// a message naming `what` ("luminance Hessian"). True when the step can be used.
bool AcceptDenseStep(const DenseStep& step, const std::string& what, ServoCommand& out);

// The columns of L (N x 6) that mask selects, followed by `extra` zero columns for the caller.
Eigen::MatrixXd MaskedColumns(const Eigen::MatrixXd& L, const std::array<bool, 6>& mask,
                              int extra = 0);
// The first masked-count entries of x as a twist (the other DOF zero).
Vector6d UnmaskTwist(const Eigen::VectorXd& x, const std::array<bool, 6>& mask);

// What the dense laws (pgm_law.cc, dom_law.cc) report about an image against the taught one,
// whatever their features: the RMS intensity error on [0, 1] over the image minus `border` (the
// luminance law's error_norm, so tolerances compare across the dense laws), and m00, the
// photometric area of the whole image (moments' m00: I / 255 times 1 / (fx fy) per pixel),
// against which the laws judge target loss (servo.lost_m00_fraction).
struct DenseImageFacts {
  double rms = 0, m00 = 0;
};
DenseImageFacts CompareImages(const GrayImage& I, const GrayImage& desired, int border,
                              const Intrinsics& k);

}  // namespace pmvs
