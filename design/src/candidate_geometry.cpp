#include <vca/design/candidate_geometry.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include <vca/common/error.hpp>
#include <vca/common/units.hpp>

namespace vca::design {

namespace {

constexpr double mm = common::units::mm;

// Lengths as whole numbers of grid steps. When the grid divides a millimetre (1 um: 1000 steps
// per mm) a length n is made as (n / steps_per_mm) * mm, i.e. exactly what the case reader
// makes of the decimal text "n / steps_per_mm" in mm, so a snapped geometry written by
// cvca_toml_text and read back is bit-identical. All comparisons (x3 + l_m >= s, slivers) are
// done on the integers, where round-off cannot reach.
struct Grid {
  double step;
  double per_mm = 0;  // mm / step when a whole number, else 0
  explicit Grid(double g) : step(g) {
    const double q = mm / g;
    if (q >= 1 && std::abs(q - std::round(q)) < 1e-9 * q) per_mm = std::round(q);
  }
  long long nearest(double v) const { return std::llround(v / step); }
  double value(long long n) const { return per_mm > 0 ? (static_cast<double>(n) / per_mm) * mm : static_cast<double>(n) * step; }
  std::string text(long long n) const { return fmt::format("{:.12g}", value(n) / mm); }  // in mm
};

std::string mm_text(double v) { return fmt::format("{:.12g}", v / mm); }

}  // namespace

CandidateTemplate candidate_template(const DesignSettings& s) {
  CandidateTemplate t;
  if (s.case_cvca) t.base = *s.case_cvca;
  const bool same_c = s.case_cvca && s.case_cvca->c == s.spec.c;
  t.base.c = s.spec.c;
  t.base.c_in = same_c ? s.case_cvca->c_in : 0.5 * s.spec.c;
  t.base.s = s.spec.s;
  t.base.N = s.spec.N;
  t.base.core_material = s.core_material;
  t.base.magnet_material = s.magnet_material;
  t.base.coil_material = s.coil_material;
  t.base.x = std::clamp(t.base.x, 0.0, t.base.s);
  t.base.I = 0;
  t.base.current_given = false;
  return t;
}

CircuitGeometry circuit_geometry(const mesh::CvcaParams& p) {
  const double J = p.current_given ? p.I * p.N / p.coil_area() : p.J;
  return {p.r, p.g, p.r_m, p.l_m, p.l, J};
}

CandidateGeometry candidate_geometry(const DesignSettings& s, const CandidateTemplate& t, const CircuitGeometry& geo) {
  if (!(s.stator_safety_factor > 0))
    throw common::InputError(s.file, "design.stator_safety_factor", 0,
                     fmt::format("must be positive (got {})", s.stator_safety_factor));
  if (!(t.grid > 0) || t.stator_grid < 0)
    throw common::InputError(s.file, "grid", 0, fmt::format("candidate grid {} m / stator grid {} m must be positive", t.grid, t.stator_grid));
  const Grid G(t.grid);
  // x1..x3 of the flux rule are rounded up to multiples of m grid steps.
  const long long m = t.stator_grid > 0 ? std::max(1LL, std::llround(t.stator_grid / t.grid)) : 1;
  auto up_stator = [&](double v) {
    return static_cast<long long>(std::ceil(v / (static_cast<double>(m) * t.grid) - 1e-9)) * m;
  };
  auto round_up_to_m = [&](long long n) { return (n + m - 1) / m * m; };  // n >= 0

  CandidateGeometry cg;
  mesh::CvcaParams& p = cg.cvca;
  p = t.base;
  const long long warn_steps = static_cast<long long>(std::ceil(t.feature_warn / t.grid - 1e-9));
  const long long nr = G.nearest(geo.r), ng = G.nearest(geo.g), nrm0 = G.nearest(geo.r_m),
                  nlm = G.nearest(geo.l_m), nl = G.nearest(geo.l), nc = G.nearest(t.base.c),
                  ncin = G.nearest(t.base.c_in), ns = G.nearest(t.base.s),
                  nx = std::clamp(G.nearest(t.base.x), 0LL, std::max(0LL, ns));
  // An air ring beside the magnet thinner than the mesh size: fill it with magnet (r_m = r, the
  // exact front's value where P < P_max, T5.29).
  long long nrm = nrm0;
  if (t.close_slivers && nr - nrm0 > 0 && nr - nrm0 < warn_steps) {
    nrm = nr;
    const double ratio = static_cast<double>(nr) * static_cast<double>(nr) /
                         (static_cast<double>(nrm0) * static_cast<double>(nrm0));
    cg.warnings.push_back(fmt::format(
        "r_m raised from {} to r = {} mm: the air ring r - r_m = {} mm beside the magnet would have been a sliver "
        "below the mesh size {} mm (magnet flux x {:.4f})", G.text(nrm0), G.text(nr), G.text(nr - nrm0),
        mm_text(t.feature_warn), ratio));
  }
  p.r = G.value(nr);
  p.g = G.value(ng);
  p.r_m = G.value(nrm);
  p.l_m = G.value(nlm);
  p.l = G.value(nl);
  p.c = G.value(nc);
  p.c_in = G.value(ncin);
  p.s = G.value(ns);
  p.x = G.value(nx);
  p.J = geo.J;
  p.I = 0;
  p.current_given = false;

  // Stator: the flux rule (T5.30) on the snapped geometry, with the magnet's working point on its
  // line (T5.28) for stator_flux = "working_point" and the template's stroke for x3.
  const CircuitGeometry snapped{p.r, p.g, p.r_m, p.l_m, p.l, p.J};
  CircuitSpec spec = s.spec;
  spec.c = p.c;
  spec.s = p.s;
  spec.N = p.N;
  DesignSettings sz = s;
  sz.spec = spec;
  const double B_m = forward_circuit(spec, s.line, snapped).B_m;
  cg.rule = size_stator(sz, snapped, stator_flux(s, p.r_m, B_m), false);

  long long n1 = 0, n2 = 0, n3 = 0;
  if (t.keep_stator) {
    n1 = G.nearest(t.base.x1);
    n2 = G.nearest(t.base.x2);
    n3 = G.nearest(t.base.x3);
  } else {
    n1 = up_stator(cg.rule.x1);
    n2 = up_stator(cg.rule.x2);
    n3 = up_stator(cg.rule.x3);
  }
  // The coil (length l + s) must clear the bottom plate at x = 0: x3 + l_m >= s, on the integers.
  if (n3 + nlm < ns) {
    const long long old = n3;
    n3 = t.keep_stator ? ns - nlm : round_up_to_m(ns - nlm);
    cg.warnings.push_back(fmt::format(
        "x3 raised from {} to {} mm so that the coil (length l + s) clears the bottom plate at x = 0 "
        "(x3 + l_m >= s)", G.text(old), G.text(n3)));
  }
  // A flux-rule stator with x1 just above s - l_m would leave a sliver of air between the plate
  // and the coil at x = 0: raise x3 so the clearance is at least feature_warn.
  if (t.close_slivers && !t.keep_stator && n3 + nlm - ns > 0 && n3 + nlm - ns < warn_steps) {
    const long long old = n3;
    n3 = round_up_to_m(ns - nlm + warn_steps);
    cg.warnings.push_back(fmt::format(
        "x3 raised from {} to {} mm: the clearance x3 + l_m - s between the bottom plate and the coil "
        "at x = 0 would have been {} mm, a sliver below the mesh size {} mm",
        G.text(old), G.text(n3), G.text(old + nlm - ns), mm_text(t.feature_warn)));
  }
  p.x1 = G.value(n1);
  p.x2 = G.value(n2);
  p.x3 = G.value(n3);
  cg.stator = cg.rule;
  cg.stator.x1 = p.x1;
  cg.stator.x2 = p.x2;
  cg.stator.x3 = p.x3;
  cg.stator.R_A = p.R_A();
  cg.stator.L_A = p.L_A();

  if (t.keep_stator) {
    auto thinner = [&](double kept, double rule, const char* name, const char* what) {
      if (kept < rule * (1 - 1e-9))
        cg.warnings.push_back(fmt::format(
            "{} = {} mm (kept from the case) is thinner than the flux rule's {:.3f} mm for {:.3g} x the "
            "magnet flux at B_limit = {:.3g} T: the {} may saturate", name, mm_text(kept), rule / mm,
            s.stator_safety_factor, s.B_limit, what));
    };
    thinner(p.x1, cg.rule.x1, "x1", "bottom plate");
    thinner(p.x2, cg.rule.x2, "x2", "outer shell");
  } else {
    auto differs = [&](double cand, double opt, const char* name, const char* key) {
      if (std::abs(cand - opt) > 0.5 * t.grid)
        cg.warnings.push_back(fmt::format("the candidate's {} = {} mm differs from [design] {} = {} mm the design "
                                          "was optimised for", name, mm_text(cand), key, mm_text(opt)));
    };
    differs(p.c, s.spec.c, "c", "c_mm");
    differs(p.s, s.spec.s, "s", "s_mm");
  }

  // Features the mesher must resolve. Those marked optional are absent when zero.
  struct Feature {
    const char* name;
    const char* what;
    long long n;
    bool optional;
  };
  const Feature features[] = {
      {"r", "core radius", nr, false},
      {"r_m", "magnet radius", nrm, false},
      {"l_m", "magnet length", nlm, false},
      {"l", "pole-piece thickness", nl, false},
      {"g - c", "coil thickness", ng - nc, false},
      {"x1", "bottom plate thickness", n1, false},
      {"x2", "outer shell thickness", n2, false},
      {"x3", "lower yoke height", n3, false},
      {"r - r_m", "air ring beside the magnet", nr - nrm, true},
      {"c_in", "clearance between core and coil", ncin, true},
      {"c - c_in", "clearance between coil and shell", nc - ncin, true},
      {"x3 + l_m - s", "clearance between the bottom plate and the coil at x = 0", n3 + nlm - ns, true},
      {"x", "coil top above the pole face at the case's x", nx, true},
  };
  for (const auto& f : features) {
    if (f.optional && f.n == 0) continue;
    if (f.n <= 0)
      cg.warnings.push_back(fmt::format("{} = {} mm ({}) is not positive: the geometry cannot be built", f.name,
                                        G.text(f.n), f.what));
    else if (G.value(f.n) < t.feature_warn)
      cg.warnings.push_back(fmt::format("{} = {} mm ({}) is thinner than the local mesh size {} mm: the mesh is "
                                        "refined there", f.name, G.text(f.n), f.what, mm_text(t.feature_warn)));
  }
  return cg;
}

CandidateGeometry case_candidate(const DesignSettings& s, const mesh::CvcaParams& cvca, double feature_warn) {
  CandidateTemplate t;
  t.base = cvca;
  t.keep_stator = true;
  t.close_slivers = false;
  t.feature_warn = feature_warn;
  CandidateGeometry cg = candidate_geometry(s, t, circuit_geometry(cvca));
  if (cvca.current_given) {  // the case's own current, exactly
    cg.cvca.current_given = true;
    cg.cvca.I = cvca.I;
    cg.cvca.J = cvca.J;
  }
  return cg;
}

std::string cvca_toml_text(const mesh::CvcaParams& p) {
  // 12 significant digits: a length on the 1 um grid prints as its exact decimal in mm (and reads
  // back bit-identical); other values keep 1e-12 relative.
  auto num = [](double v) { return fmt::format("{:.12g}", v); };
  auto len = [](double v) { return mm_text(v); };
  std::string s = "[cvca]\n";
  s += fmt::format("r_mm = {}\ng_mm = {}\nr_m_mm = {}\nl_m_mm = {}\nl_mm = {}\n", len(p.r), len(p.g),
                   len(p.r_m), len(p.l_m), len(p.l));
  s += fmt::format("c_mm = {}\nc_in_mm = {}\ns_mm = {}\nN = {}\n", len(p.c), len(p.c_in), len(p.s), num(p.N));
  if (p.current_given)
    s += fmt::format("I_A = {}\n", num(p.I));
  else
    s += fmt::format("J_A_per_mm2 = {}\n", num(p.J / common::units::A_per_mm2));
  s += fmt::format("x1_mm = {}\nx2_mm = {}\nx3_mm = {}\nx_mm = {}\n", len(p.x1), len(p.x2), len(p.x3), len(p.x));
  s += fmt::format("core_material = \"{}\"\nmagnet_material = \"{}\"\ncoil_material = \"{}\"\n", p.core_material,
                   p.magnet_material, p.coil_material);
  constexpr double pi = std::numbers::pi;
  auto is = [&](double a) { return std::abs(p.direction - a) < 1e-12; };
  const std::string dir = is(pi / 2)    ? "\"+z\""
                          : is(-pi / 2) ? "\"-z\""
                          : is(0)       ? "\"+r\""
                          : is(pi)      ? "\"-r\""
                                        : num(p.direction / common::units::deg);
  s += fmt::format("magnetisation = {}\ncurrent_direction = \"{}\"\n", dir, p.coil_sign < 0 ? "-phi" : "+phi");
  return s;
}

AnalyticPrediction analytic_prediction(const DesignSettings& s, const mesh::CvcaParams& p) {
  CircuitSpec spec = s.spec;
  spec.c = p.c;
  spec.s = p.s;
  spec.N = p.N;
  AnalyticPrediction a;
  a.forward = forward_circuit(spec, s.line, circuit_geometry(p));
  // -z magnet with +phi current: F > 0 (README, "One convention to know"); each flip flips it.
  const double sz = std::sin(p.direction);
  if (std::abs(sz) > 1e-9) a.force_sign = (sz < 0 ? 1.0 : -1.0) * (p.coil_sign < 0 ? -1.0 : 1.0);
  a.F_signed = a.force_sign * a.forward.F;
  a.B_g = a.forward.B_g;
  return a;
}

}  // namespace vca::design
