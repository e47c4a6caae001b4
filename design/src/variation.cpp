#include <vca/design/variation.hpp>

#include <algorithm>
#include <cmath>

namespace vca::design {

// (T5.25) For parents y1 < y2 and u ~ U[0,1):
//   beta   = 1 + 2 (y1 - lo) / (y2 - y1)        (for the child on y1's side; hi - y2 for y2's)
//   alpha  = 2 - beta^-(eta+1)
//   beta_q = (u alpha)^(1/(eta+1))                   if u <= 1/alpha
//          = (1 / (2 - u alpha))^(1/(eta+1))         otherwise
//   c1 = (y1 + y2 - beta_q (y2 - y1)) / 2,  c2 = (y1 + y2 + beta_q (y2 - y1)) / 2
// The truncation by alpha is what keeps children inside the bounds: the unbounded SBX density is
// renormalised over the part of its support that maps into [lo, hi].
void sbx_crossover(const double* p1, const double* p2, double* c1, double* c2, const double* lo,
                   const double* hi, std::size_t n, double eta, Rng& rng) {
  const double e1 = 1.0 / (eta + 1.0);
  auto beta_q = [&](double beta, double u) {
    const double alpha = 2.0 - std::pow(beta, -(eta + 1.0));
    return u <= 1.0 / alpha ? std::pow(u * alpha, e1) : std::pow(1.0 / (2.0 - u * alpha), e1);
  };
  for (std::size_t i = 0; i < n; ++i) {
    c1[i] = p1[i];
    c2[i] = p2[i];
    if (rng.uniform() > 0.5) continue;
    if (std::abs(p1[i] - p2[i]) <= 1e-14 * std::max(1.0, std::abs(hi[i] - lo[i]))) continue;
    const double y1 = std::min(p1[i], p2[i]);
    const double y2 = std::max(p1[i], p2[i]);
    const double d = y2 - y1;
    const double u = rng.uniform();
    double a = 0.5 * ((y1 + y2) - beta_q(1.0 + 2.0 * (y1 - lo[i]) / d, u) * d);
    double b = 0.5 * ((y1 + y2) + beta_q(1.0 + 2.0 * (hi[i] - y2) / d, u) * d);
    a = std::clamp(a, lo[i], hi[i]);
    b = std::clamp(b, lo[i], hi[i]);
    if (rng.coin()) std::swap(a, b);
    c1[i] = a;
    c2[i] = b;
  }
}

// (T5.26) With d1 = (y - lo)/(hi - lo), d2 = (hi - y)/(hi - lo), u ~ U[0,1):
//   u <  1/2: delta_q = [2u + (1 - 2u)(1 - d1)^(eta+1)]^(1/(eta+1)) - 1
//   u >= 1/2: delta_q = 1 - [2(1 - u) + 2(u - 1/2)(1 - d2)^(eta+1)]^(1/(eta+1))
//   y' = y + delta_q (hi - lo), which lies in [lo, hi] by construction (clamped for rounding).
void polynomial_mutation(double* x, const double* lo, const double* hi, std::size_t n, double eta,
                         double pm, Rng& rng) {
  const double e1 = 1.0 / (eta + 1.0);
  for (std::size_t i = 0; i < n; ++i) {
    if (rng.uniform() >= pm) continue;
    const double span = hi[i] - lo[i];
    if (!(span > 0)) continue;
    const double y = x[i];
    const double d1 = (y - lo[i]) / span;
    const double d2 = (hi[i] - y) / span;
    const double u = rng.uniform();
    double dq;
    if (u < 0.5) {
      const double v = 2.0 * u + (1.0 - 2.0 * u) * std::pow(1.0 - d1, eta + 1.0);
      dq = std::pow(v, e1) - 1.0;
    } else {
      const double v = 2.0 * (1.0 - u) + 2.0 * (u - 0.5) * std::pow(1.0 - d2, eta + 1.0);
      dq = 1.0 - std::pow(v, e1);
    }
    x[i] = std::clamp(y + dq * span, lo[i], hi[i]);
  }
}

}  // namespace vca::design
