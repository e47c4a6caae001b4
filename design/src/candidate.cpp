#include <vca/design/candidate.hpp>
#include <vca/design/candidate_geometry.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include <fmt/format.h>

#include <vca/common/constants.hpp>
#include <vca/common/units.hpp>

namespace vca::design {

using common::constants::mu0;
using common::constants::pi;

double stator_flux(const DesignSettings& s, double r_m, double B_m) {
  return (s.stator_flux == StatorFlux::Remanence ? s.line.Br : B_m) * pi * r_m * r_m;
}

// (T5.30) With ideal iron and no leakage the whole magnet flux Phi passes, in turn, the lower
// yoke (axially, section pi r^2), the bottom plate (radially: at radius rho <= r it carries
// Phi rho^2/r^2 through 2 pi rho x1, most densely at rho = r; beyond r the full Phi through
// 2 pi rho x1 > 2 pi r x1), the shell (axially, section pi (R_A^2 - (r+g)^2)), the gap and the
// pole's side 2 pi r l. Requiring B <= B_lim in plate and shell:
//   x1 = Phi / (2 pi r B_lim),   x2 = sqrt((r + g)^2 + Phi / (pi B_lim)) - (r + g).
// The yoke height x3 carries no flux-density requirement (its section is pi r^2 whatever x3 is);
// it must let the coil (length l + s) clear the plate at x = 0 (x3 + l_m >= s, paper_cvca.md),
// and is made at least x1 so that the flux turning from yoke into plate has the plate's section:
//   x3 = max(x1, s - l_m).
// Not sized here: the core (section pi r^2 carries Phi <= B_r pi r_m^2 <= B_r pi r^2, below B_lim
// for B_r < B_lim; reported as B_core) and the pole's side, which carries B_g itself (T5.6).
StatorSizing size_stator(const DesignSettings& s, const CircuitGeometry& geo, double Phi, bool round_up_mm) {
  StatorSizing st;
  st.Phi = Phi;
  const double Bl = s.B_limit;
  const double Phi_s = Phi * s.stator_safety_factor;  // sized flux: B <= B_lim / factor
  st.x1 = Phi_s / (2.0 * pi * geo.r * Bl);
  const double ri = geo.r + geo.g;
  st.x2 = std::sqrt(ri * ri + Phi_s / (pi * Bl)) - ri;
  st.x3 = std::max(st.x1, s.spec.s - geo.l_m);
  if (round_up_mm) {
    auto up = [](double x) { return std::ceil(x / common::units::mm - 1e-9) * common::units::mm; };
    st.x1 = up(st.x1);
    st.x2 = up(st.x2);
    st.x3 = up(st.x3);
  }
  st.B_core = Phi / (pi * geo.r * geo.r);
  st.R_A = ri + st.x2;
  st.L_A = st.x1 + st.x3 + geo.l_m + geo.l;
  return st;
}

// (T5.32) g = G_m l_m / B_g (G_m = -mu0 H_m) and u = l B_g are kept, so B_g' gives
// l' = u / B_g', l_m' = g B_g' / G_m, and P = rho J F (1/B_g' + s/u). The admissible B_g' lie in
//   lo = max(B_g,min, G_m l_m,min / g, u / l_max, B_P),  B_P = 1 / (P_max/(rho J F) - s/u),
//   hi = min(B_g,max, G_m l_m,max / g, u / l_min).
// MinPower takes clamp(B_lim, lo, hi): the highest B_g (least power), but not above the iron's
// limit, since the pole's side carries B_g itself (T5.6); MinMagnet takes lo.
DesignVariables apply_family_rule(const DesignSettings& s, const DesignVariables& v) {
  if (s.family == FamilyRule::None || !(v.B_g > 0 && v.l > 0 && v.l_m > 0 && v.J > 0)) return v;
  const double Gm = -mu0 * s.spec.H_m;
  const double g = Gm * v.l_m / v.B_g;
  const double u = v.l * v.B_g;
  const double rjf = s.spec.rho * v.J * s.spec.F;
  const double denom = s.spec.P_max / rjf - s.spec.s / u;
  if (!(denom > 0)) return v;
  const double inf = std::numeric_limits<double>::infinity();
  const double lo = std::max({s.bounds.B_g.lo, Gm * s.bounds.l_m.lo / g, u / s.bounds.l.hi, 1.0 / denom});
  const double hi = std::min({s.bounds.B_g.hi, Gm * s.bounds.l_m.hi / g, s.bounds.l.lo > 0 ? u / s.bounds.l.lo : inf});
  if (!(lo <= hi)) return v;
  const double B = s.family == FamilyRule::MinPower ? std::clamp(s.B_limit, lo, hi) : lo;
  DesignVariables w = v;
  w.B_g = B;
  w.l = u / B;
  w.l_m = g * B / Gm;
  return w;
}

// (T5.31) Objectives normalised by the ideal z* and the worst value z^w over the candidates:
// fhat_k = (f_k - z*_k) / (z^w_k - z*_k). Knee: min sum_k fhat_k (the point farthest below the
// plane through the normalised extremes e_k); compromise: min |fhat|_2; nearest: min |f - t|_2.
// Ties go to the lower index.
std::size_t select_index(const DesignSettings& s, const std::vector<double>& f) {
  const std::size_t n = f.size() / 3;
  if (n == 0) throw std::invalid_argument("select_index: empty front");
  const double lim[3] = {s.limits.r, s.limits.g, s.limits.r_m};
  std::vector<std::size_t> cand;
  for (std::size_t i = 0; i < n; ++i)
    if (f[3 * i] <= lim[0] && f[3 * i + 1] <= lim[1] && f[3 * i + 2] <= lim[2]) cand.push_back(i);
  if (cand.empty()) {
    cand.resize(n);
    std::iota(cand.begin(), cand.end(), std::size_t{0});
  }
  double zlo[3], zhi[3];
  for (int k = 0; k < 3; ++k) {
    zlo[k] = std::numeric_limits<double>::infinity();
    zhi[k] = -zlo[k];
    for (std::size_t i : cand) {
      zlo[k] = std::min(zlo[k], f[3 * i + k]);
      zhi[k] = std::max(zhi[k], f[3 * i + k]);
    }
  }
  auto score = [&](std::size_t i) {
    double sum = 0, sq = 0, near = 0;
    for (int k = 0; k < 3; ++k) {
      const double span = zhi[k] - zlo[k];
      const double h = span > 0 ? (f[3 * i + k] - zlo[k]) / span : 0.0;
      sum += h;
      sq += h * h;
      const double d = f[3 * i + k] - s.select_near[static_cast<std::size_t>(k)];
      near += d * d;
    }
    switch (s.selection) {
      case SelectionRule::Knee: return sum;
      case SelectionRule::Compromise: return sq;
      default: return near;
    }
  };
  std::size_t best = cand.front();
  double best_score = score(best);
  for (std::size_t i : cand) {
    const double sc = score(i);
    if (sc < best_score) {
      best = i;
      best_score = sc;
    }
  }
  return best;
}

CircuitGeometry geometry_of(const CircuitDesign& d) {
  return {d.r, d.g, d.r_m, d.var.l_m, d.var.l, d.var.J};
}

// (T5.33) Round r, r_m, l, l_m up (more core, magnet and pole: more force) and g to the nearest
// millimetre (both ways trade coil window against gap flux), keeping r_m <= r and g > c; then
// solve (T5.4) for J at the forward B_g: J = F / (2 pi (r + g/2) l (g - c) B_g).
RoundedDesign round_design(const DesignSettings& s, const CircuitDesign& d) {
  RoundedDesign rd;
  const double mm = common::units::mm;
  auto rnd = [&](double x) { return std::round(x / mm) * mm; };
  auto up = [&](double x) { return std::ceil(x / mm - 1e-9) * mm; };
  CircuitGeometry geo = geometry_of(d);
  if (s.round_to_mm) {
    geo.r = std::max(mm, up(d.r));
    geo.r_m = std::clamp(up(d.r_m), mm, geo.r);
    geo.g = rnd(d.g);
    if (!(geo.g > s.spec.c)) geo.g = (std::floor(s.spec.c / mm + 1e-9) + 1.0) * mm;
    geo.l = std::max(mm, up(d.var.l));
    geo.l_m = std::max(mm, up(d.var.l_m));
  }
  rd.at_design_J = forward_circuit(s.spec, s.line, geo);
  const double k = 2.0 * pi * (geo.r + 0.5 * geo.g) * geo.l * (geo.g - s.spec.c) * rd.at_design_J.B_g;
  // With a space-mapping correction (T5.42) the circuit must give F_N / k_F(l/g).
  const double F_asked = s.correction.identity() ? s.spec.F : s.spec.F / s.correction.force_factor(geo.l, geo.g);
  rd.J_required = F_asked / k;
  if (s.round_to_mm) {
    const double step = 0.1 * common::units::A_per_mm2;
    rd.J_required = std::ceil(rd.J_required / step - 1e-9) * step;
  }
  geo.J = rd.J_required;
  rd.geo = geo;
  rd.at_required_J = forward_circuit(s.spec, s.line, geo);
  const bool J_ok = rd.J_required <= s.bounds.J.hi * (1 + 1e-12);
  const bool P_ok = rd.at_required_J.P <= s.spec.P_max * (1 + 1e-12);
  rd.feasible = J_ok && P_ok;
  if (!J_ok) rd.note += fmt::format("J_required = {:.3f} A/mm^2 exceeds J_max. ", rd.J_required / common::units::A_per_mm2);
  if (!P_ok) rd.note += fmt::format("P = {:.2f} W exceeds P_max. ", rd.at_required_J.P);
  if (s.correction.q_min > 0 && geo.l < s.correction.q_min * geo.g * (1 - 1e-12))
    rd.note += fmt::format("l = {:.3g} mm < {:.3g} g = {:.3g} mm after rounding: outside the circuit's validity (T5.43). ",
                           geo.l / mm, s.correction.q_min, s.correction.q_min * geo.g / mm);
  if (s.correction.m_min > 0 && geo.l_m < s.correction.m_min * s.spec.s * (1 - 1e-12))
    rd.note += fmt::format("l_m = {:.3g} mm < {:.3g} s: outside the circuit's validity (T5.43). ", geo.l_m / mm,
                           s.correction.m_min);
  if (rd.at_design_J.B_g > s.B_limit)
    rd.note += fmt::format("Forward B_g = {:.2f} T exceeds the iron limit {:.2f} T (the pole side saturates). ",
                           rd.at_design_J.B_g, s.B_limit);
  return rd;
}

// The template's fields (the case's magnetisation, current direction, c_in, x and the
// optimisation's c, s, N, materials: candidate_template) with the design's geometry and stator,
// unsnapped. candidate_geometry() is the same assembly after snapping.
mesh::CvcaParams to_cvca_params(const DesignSettings& s, const CircuitGeometry& geo, const StatorSizing& st) {
  mesh::CvcaParams p = candidate_template(s).base;
  p.r = geo.r;
  p.g = geo.g;
  p.r_m = geo.r_m;
  p.l_m = geo.l_m;
  p.l = geo.l;
  p.J = geo.J;
  p.I = 0;
  p.current_given = false;
  p.x1 = st.x1;
  p.x2 = st.x2;
  p.x3 = st.x3;
  return p;
}

}  // namespace vca::design
