// The dense form of the moments' interaction matrix (servo.depth other than plane; docs/domain.md,
// "Depth"): with brightness constancy dI/dt = L_I v at every pixel (features/luminance.h, eq. 13
// of Collewet & Marchand 2011),
//   L_mpq = sum over pixels of x^p y^q w(x, y) L_I(x, y, Z(x, y)) dA,
// for any depth Z per pixel; w = 1 for the photometric moments, exp(-K r^4) for the weighted ones
// (moments/weighted_moments.h). L_I's gradient is the sixth-order central difference
// (features/photometric_interaction.h). The closed form of eq. (29) is this sum moved onto the
// polynomial by summation by parts; that difference is exact for polynomials up to degree 6, and
// x^p y^q times the flow of a plane has degree p + q + 3 at most, so on a plane, with the image
// black within 6 pixels of its border, the two agree to rounding (tests/math/depth_interaction_test.cc).
#pragma once
#include "core/image.h"
#include "core/intrinsics.h"
#include "core/inverse_depth.h"
#include "moments/moment_jets.h"
#include "moments/moments.h"

namespace pmvs {

// Jets of order `order` whose values are m's (m(p, q) for p + q <= order, the moments of I with
// the same scale, pixel area and weight) and whose rows are the dense sums above. I in gray
// levels, times intensity_scale as the moments take it; weight_K > 0 weights by exp(-K r^4).
MomentJets DenseMomentJets(const Moments& m, const GrayImage& I, const Intrinsics& k,
                           const InverseDepth& zi, double intensity_scale, int order,
                           double weight_K = 0);

}  // namespace pmvs
