// Discrete orthogonal moments (Chen, Meng, Liu, "Direct visual servoing based on discrete orthogonal
// moments", arXiv 2304.14012, 2023): phi_nm = sum I(u, v) t_n(x) t_m(y) over the pixels of the
// image minus a border, x, y = 0..N-1 the grid indices of the columns and rows, t_n the
// orthonormal Tchebichef, Krawtchouk or Hahn functions (weighted polynomials), n + m <= order.
// Their interaction matrix is the same sum over the photometric interaction L_I
// (features/photometric_interaction.h); it is computed here without forming L_I: the gradient's
// sum against t_n is a sum of I against the difference operator's adjoint applied to t_n, and a
// factor x or y is the three-term recurrence (docs/direct_laws.md, "Discrete orthogonal moments").
#pragma once
#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

#include "core/image.h"
#include "core/intrinsics.h"
#include "core/inverse_depth.h"
#include "features/photometric_interaction.h"

namespace pmvs {

enum class DomFamily { kTchebichef, kKrawtchouk, kHahn };

// The families' names ("tchebichef", "krawtchouk", "hahn"), for the schema (servo.dom.family).
const std::vector<std::pair<std::string, DomFamily>>& DomFamilyNames();
const char* DomFamilyName(DomFamily f);

// One axis's parameters: Krawtchouk's p in (0, 1), Hahn's alpha, beta >= 0 (weight
// C(alpha + x, x) C(beta + N - 1 - x, N - 1 - x), heavier towards x = N - 1 as alpha grows).
struct DomAxisParameters {
  double p = 0.5;
  double alpha = 0, beta = 0;
};

// t_n(x), n = 0..order, x = 0..N-1 (row n), orthonormal on the grid: sum_x t_n t_m = delta_nm,
// by the three-term recurrence x t_n = a_{n+1} t_{n+1} + b_n t_n + a_n t_{n-1} (a(0) = 0), which
// a and b also hold (n = 0..order, and a(order + 1)).
struct DomPolynomials {
  Eigen::MatrixXd t;
  Eigen::VectorXd a, b;
};

// Throws MathError for N < 2, a negative order, p outside (0, 1) or negative alpha, beta.
DomPolynomials ComputeDomPolynomials(DomFamily f, int N, int order, const DomAxisParameters& q);

// The index pairs (n, m), n + m <= order, in the order of the feature vector: n outer, m inner.
std::vector<std::pair<int, int>> DomIndices(int order);

// The summation grid: the image minus `border` pixels on each side (border >= kPhotometricMargin).
struct DomGrid {
  int width = 0, height = 0, border = 0;
  int nx() const { return width - 2 * border; }
  int ny() const { return height - 2 * border; }
};
// Throws InputError naming servo.dom.border_px.
DomGrid MakeDomGrid(int width, int height, int border);

// The two axes' functions up to some order (at least the moments' order + 2 for an interaction
// matrix).
struct DomBasis {
  DomGrid grid;
  DomPolynomials x, y;
};
DomBasis MakeDomBasis(DomFamily f, const DomGrid& grid, int order, const DomAxisParameters& qx,
                      const DomAxisParameters& qy);

// The sums that a basis gives for one image (I in gray levels, scaled to [0, 1]): the moments
// phi(n, m) and the gradient's moments Mx(n, m) = sum t_n t_m I_x, My(n, m) = sum t_n t_m I_y
// (I_x = fx dI/du: the gradient on the normalised plane), n, m up to the basis's order.
struct DomProjection {
  Eigen::MatrixXd phi, Mx, My;
  bool has_gradient = false;
};
// with_gradient: also Mx, My (needed for an interaction matrix).
DomProjection ProjectDom(const GrayImage& I, const Intrinsics& k, const DomBasis& basis,
                         bool with_gradient);

// The moments n + m <= order as a vector (DomIndices' order); order <= the basis's order.
Eigen::VectorXd DomMoments(const DomProjection& p, int order);
// Their interaction matrix, one row per moment, for the plane 1/Z = A x + B y + C; order + 2 <=
// the basis's order, and the projection has the gradient's moments.
Eigen::MatrixXd DomInteraction(const DomProjection& p, const DomBasis& basis, const Intrinsics& k,
                               const Plane& plane, int order);
// The same interaction for any depth (servo.depth, docs/domain.md, "Depth"): the luminance
// interaction L_I(x, Z(x)) of each pixel (features/photometric_interaction.h) summed against
// t_n(u) t_m(v). Only the translational columns depend on Z: they are the sums of I_x / Z and
// I_y / Z against the basis (the vz column through the recurrence's x t_n, as in the plane's
// form), with the same difference operator as p's gradient; the rotational columns are the plane
// form's, from p (I's projection with its gradient). A pixel without a return adds nothing to the
// translational sums (1/Z = 0). With the plane's depth it equals DomInteraction to rounding:
// summation by parts moves the same sums onto the basis (tests/math/depth_interaction_test.cc).
Eigen::MatrixXd DomInteractionPerPixel(const GrayImage& I, const DomProjection& p,
                                       const Intrinsics& k, const DomBasis& basis,
                                       const InverseDepth& zi, int order);

// The parameters that the paper places from the image (docs/direct_laws.md, "Parameters from the
// image"): the intensity centroid of each image on the grid, averaged over the current and the
// desired image; Krawtchouk's p puts the weight's mean there; Hahn's alpha + beta shrinks from
// 20 (N - 1) to 0.01 as the images' spread about it grows from three binomial standard deviations
// to the whole grid.
struct DomImageStats {
  double cx = 0, cy = 0;  // centroid, grid indices
  Eigen::VectorXd mx, my;  // the intensity marginals over the grid's columns and rows
};
DomImageStats ComputeDomImageStats(const GrayImage& I, const DomGrid& grid);
void PlaceDomParameters(DomFamily f, const DomImageStats& current, const DomImageStats& desired,
                        const DomGrid& grid, DomAxisParameters& qx, DomAxisParameters& qy);

}  // namespace pmvs
