#include "moments/moment_jets.h"

#include <cmath>
#include <string>

#include "core/error.h"

namespace pmvs {

PointFlow ImagePointFlow(const Plane& plane) {
  const Poly x = Poly::Monomial(1, 0), y = Poly::Monomial(0, 1), one = Poly::Constant(1);
  const Poly inv_z = x * plane.A + y * plane.B + one * plane.C;  // eq. (11)
  PointFlow f;
  // Columns of L_x (eq. 10): (vx, vy, vz, wx, wy, wz).
  f.fx[0] = inv_z * -1.0;       f.fy[0] = Poly();
  f.fx[1] = Poly();             f.fy[1] = inv_z * -1.0;
  f.fx[2] = x * inv_z;          f.fy[2] = y * inv_z;
  f.fx[3] = x * y;              f.fy[3] = one + y * y;
  f.fx[4] = (one + x * x) * -1; f.fy[4] = x * y * -1.0;
  f.fx[5] = y;                  f.fy[5] = x * -1.0;
  return f;
}

double IntegrateAgainst(const Poly& P, const Moments& m) {
  const Eigen::MatrixXd& c = P.coefficients();
  double sum = 0;
  for (int i = 0; i < c.rows(); ++i)
    for (int j = 0; j < c.cols(); ++j) {
      if (c(i, j) == 0) continue;
      if (i + j > m.order()) {
        throw MathError("moments: order " + std::to_string(i + j) + " needed, only " +
                        std::to_string(m.order()) + " computed");
      }
      sum += c(i, j) * m(i, j);
    }
  return sum;
}

Row6d InteractionRow(const Poly& f, const PointFlow& flow, const Moments& m,
                     const WeightLogGradient* weight) {
  Row6d L;
  for (int k = 0; k < 6; ++k) {
    const Poly& Fx = flow.fx[k];
    const Poly& Fy = flow.fy[k];
    Poly div = (f * Fx).Dx() + (f * Fy).Dy();  // div(f F_k)
    if (weight) div = div + f * (Fx * weight->gx + Fy * weight->gy);
    L(k) = IntegrateAgainst(div, m);
  }
  return L;
}

MomentJets ComputeMomentJets(const Moments& m, const Plane& plane,
                             const WeightLogGradient* weight, int weight_degree) {
  const int order = m.order() - 1 - weight_degree;
  if (order < 0) throw MathError("moments: order too low to compute interaction matrices");
  const PointFlow flow = ImagePointFlow(plane);
  MomentJets jets(order);
  for (int p = 0; p <= order; ++p)
    for (int q = 0; p + q <= order; ++q)
      jets(p, q) = Jet(m(p, q), InteractionRow(Poly::Monomial(p, q), flow, m, weight));
  return jets;
}

MomentJets CentredMomentJets(const MomentJets& m) {
  const int n = m.order();
  if (m(0, 0).v == 0 || !std::isfinite(m(0, 0).v)) {
    throw MathError("moments: m00 = " + std::to_string(m(0, 0).v) +
                    " (zero-intensity image or target lost)");
  }
  const Jet xg = m(1, 0) / m(0, 0), yg = m(0, 1) / m(0, 0);
  // Powers (-xg)^i, (-yg)^j and binomial coefficients.
  std::vector<Jet> px(n + 1), py(n + 1);
  px[0] = py[0] = Jet(1.0);
  for (int i = 1; i <= n; ++i) {
    px[i] = px[i - 1] * -xg;
    py[i] = py[i - 1] * -yg;
  }
  auto binom = [](int a, int b) {
    double r = 1;
    for (int i = 1; i <= b; ++i) r = r * (a - b + i) / i;
    return r;
  };
  MomentJets mu(n);
  for (int p = 0; p <= n; ++p)
    for (int q = 0; p + q <= n; ++q) {
      Jet sum(0.0);
      for (int k = 0; k <= p; ++k)
        for (int l = 0; l <= q; ++l)
          sum += Jet(binom(p, k) * binom(q, l)) * px[p - k] * py[q - l] * m(k, l);
      mu(p, q) = sum;
    }
  return mu;
}

}  // namespace pmvs
