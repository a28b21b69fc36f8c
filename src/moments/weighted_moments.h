// Weighted photometric moments (docs/weighted_moments.md): m^w_pq = sum over pixels of
// x^p y^q w(x, y) I dA with
//   w(x, y) = exp(-K r^4),  r^2 = x^2 + y^2  (normalised coordinates),
// a smooth radial weight that vanishes at the image border. The interaction matrix of
// integral f w I dA follows from the same integration by parts as eq. (29): the border term
// integral over the border of f w I (xdot . n) ds vanishes because w does (not because the
// background is uniform), and div(f w xdot) = w (div(f xdot) + f xdot . grad(w)/w) with
// grad(w)/w = -4 K r^2 (x, y), a polynomial of degree 3. So every entry of L is again a weighted
// moment, of order up to n + 5 for a moment of order n (docs/weighted_moments.md).
#pragma once
#include <cmath>

#include "core/image.h"
#include "core/intrinsics.h"
#include "moments/moment_jets.h"
#include "moments/moments.h"

namespace pmvs {

// The extra moment orders the weight costs in ComputeMomentJets (its weight_degree): f F_k . g
// has degree n + 2 + 3, one order more than div(f F_k) by 4.
constexpr int kWeightExtraOrder = 4;

// Smallest normalised distance from the principal point to the image border (the pixel edges
// u = -1/2, u = W - 1/2, v = -1/2, v = H - 1/2): the border point with the largest weight.
double InscribedRadius(const Intrinsics& k, int width, int height);

// The automatic K: w = border_weight at the inscribed radius, hence w <= border_weight on the
// whole border (the edge midpoints nearest the principal point have the largest w).
// K = -ln(border_weight) / r_in^4. The default 1e-5 (K = 11.5 / r_in^4): the residual border
// term scales with it; at 1e-3 the third-order invariants' L fail the finite-difference check,
// at 1e-5 they are at its floor (measured: docs/weighted_moments.md, "Weight and K").
constexpr double kDefaultBorderWeight = 1e-5;
double AutoWeightK(const Intrinsics& k, int width, int height,
                   double border_weight = kDefaultBorderWeight);

// grad(w) / w = -4 K (x^2 + y^2) (x, y) as polynomials.
WeightLogGradient RadialWeightLogGradient(double K);

// w at normalised (x, y).
inline double RadialWeight(double K, double x, double y) {
  const double r2 = x * x + y * y;
  return std::exp(-K * r2 * r2);
}

// m^w_pq for p + q <= opt.order, with the same options (intensity scale, pixel area, ROI) as
// ComputeMoments. All sums are in double. K = 0 gives the ordinary moments. Throws InputError as
// ComputeMoments does, and for a negative or non-finite K.
Moments ComputeWeightedMoments(const GrayImage& image, const Intrinsics& k,
                               const MomentOptions& opt, double K);
Moments ComputeWeightedMoments(const Gray8Image& image, const Intrinsics& k,
                               const MomentOptions& opt, double K);

}  // namespace pmvs
