#include <vca/design/cvca_front.hpp>

#include <algorithm>
#include <cmath>

#include <vca/common/constants.hpp>

namespace vca::design {

// (T5.29) At fixed g let a = F / (2 pi (g - c)) and u = l B_g. Then (T5.14) r = a/(J u) - g/2,
// (T5.16) r_m^2 = 2 r u / B_m, (T5.17) P = rho J F (1/B_g + s/u). Both r and r_m fall as J u
// grows, so the best design pushes J u up until r_m = r (g7 active), i.e. r = 2u/B_m and
//   J(u) = a / (u (2u/B_m + g/2)),   r = 2u/B_m,
// and r is smallest for the smallest u (largest J) that respects J <= J_max and P <= P_max:
//   u* = max(u_J, u_P), u_J the root of (2/B_m) u^2 + (g/2) u - a/J_max = 0,
//   u_P the root of rho F J(u) (1/B_g + s/u) = P_max (both sides fall with u) with B_g at its
//   largest admissible value min(B_g,max, -mu0 H_m l_m,max / g).
// If u* exceeds u_max = B_g l_max (only for g very close to c, where r is metres), u = u_max and
// J = min(J_max, J_P), J_P = P_max / (rho F (1/B_g + s/u_max)); then r = a/(J u) - g/2 and
// r_m = sqrt(2 r u / B_m) < r (both still fall with J u, so this is the best design at g).
std::optional<FrontPoint> cvca_front_point(const CircuitSpec& spec, const CvcaBounds& bounds, double g) {
  if (!(g > spec.c)) return std::nullopt;
  const double Gm = -common::constants::mu0 * spec.H_m;  // g B_g = Gm l_m
  const double a = spec.F / (2.0 * common::constants::pi * (g - spec.c));
  const double Bm = spec.B_m;
  const double Bg_max = std::min(bounds.B_g.hi, Gm * bounds.l_m.hi / g);
  if (!(Bg_max > 0) || Bg_max < bounds.B_g.lo || Gm * bounds.l_m.lo / g > Bg_max) return std::nullopt;
  auto J_of = [&](double u) { return a / (u * (2.0 * u / Bm + 0.5 * g)); };
  auto P_of = [&](double u) { return spec.rho * spec.F * J_of(u) * (1.0 / Bg_max + spec.s / u); };
  const double qa = 2.0 / Bm, qb = 0.5 * g, qc = -a / bounds.J.hi;
  double u = (-qb + std::sqrt(qb * qb - 4.0 * qa * qc)) / (2.0 * qa);
  bool power_active = false;
  if (P_of(u) > spec.P_max) {
    power_active = true;
    double lo = u, hi = 2.0 * u;
    while (P_of(hi) > spec.P_max) hi *= 2.0;
    for (int it = 0; it < 200 && hi - lo > 1e-15 * hi; ++it) {
      const double mid = 0.5 * (lo + hi);
      (P_of(mid) > spec.P_max ? lo : hi) = mid;
    }
    u = hi;
  }
  FrontPoint fp;
  fp.g = g;
  const double u_max = Bg_max * bounds.l.hi;
  if (u > u_max) {
    u = u_max;
    const double J_P = spec.P_max / (spec.rho * spec.F * (1.0 / Bg_max + spec.s / u));
    power_active = J_P < bounds.J.hi;
    fp.var.J = std::min(bounds.J.hi, J_P);
    fp.r = a / (fp.var.J * u) - 0.5 * g;
    if (!(fp.r > 0)) return std::nullopt;
    fp.r_m = std::sqrt(2.0 * fp.r * u / Bm);
  } else {
    fp.r = fp.r_m = 2.0 * u / Bm;
    fp.var.J = J_of(u);
  }
  fp.power_active = power_active;
  fp.var.B_g = Bg_max;
  fp.var.l = std::min(u / Bg_max, bounds.l.hi);  // min: u_max / Bg_max may round above l_max
  fp.var.l_m = g * Bg_max / Gm;
  if (fp.var.J < bounds.J.lo || fp.var.l < bounds.l.lo) return std::nullopt;
  return fp;
}

std::vector<double> cvca_reference_front(const CircuitSpec& spec, const CvcaBounds& bounds,
                                         const ObjectiveLimits& limits, std::size_t samples) {
  std::vector<double> f;
  for (std::size_t i = 1; i <= samples; ++i) {
    const double g = spec.c + (limits.g - spec.c) * static_cast<double>(i) / static_cast<double>(samples);
    const auto p = cvca_front_point(spec, bounds, g);
    if (!p || p->r > limits.r || p->r_m > limits.r_m) continue;
    f.insert(f.end(), {p->r, p->g, p->r_m});
  }
  return f;
}

}  // namespace vca::design
