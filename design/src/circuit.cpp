#include <vca/design/circuit.hpp>

#include <algorithm>
#include <cmath>

#include <vca/common/constants.hpp>

namespace vca::design {

using common::constants::mu0;
using common::constants::pi;

// (T5.1)-(T5.4): F = i_w l_w B_g with l_w = 2 pi N_w (r + g/2) (T5.2) and i_w = l (g - c) J / N_w
// (T5.3): the N_w turns that lie in the pole's flux band of height l carry the current of the
// cross-section l (g - c) at density J. N_w cancels.
double lorentz_force(double r, double g, double l, double c, double J, double B_g) {
  return 2.0 * pi * (r + 0.5 * g) * l * (g - c) * J * B_g;
}

// (T5.5) Ampere around the magnet-pole-gap-shell loop with H = 0 in ideal iron:
// H_m l_m + H_g g = 0 and H_g = B_g / mu0.
double gap_from_ampere(double H_m, double l_m, double B_g) { return -mu0 * H_m * l_m / B_g; }
double magnet_field_from_ampere(double g, double l_m, double B_g) { return -g * B_g / (mu0 * l_m); }

// (T5.6) Gauss, no leakage: the flux through the magnet face pi r_m^2 leaves the pole through its
// side 2 pi r l: B_m pi r_m^2 = B_g 2 pi r l.
double magnet_flux_density_from_gauss(double r, double l, double r_m, double B_g) {
  return 2.0 * r * l * B_g / (r_m * r_m);
}

// (T5.7)-(T5.10): R = rho L_w / A, L_w = 2 pi N (r + g/2) (mean turn at the gap's centre),
// A = (g - c)(l + s) / N (the coil window (g - c) x (l + s) shared by N wires).
double coil_resistance(double rho, double N, double r, double g, double c, double l, double s) {
  return 2.0 * pi * rho * N * N * (r + 0.5 * g) / ((g - c) * (l + s));
}

// (T5.11): the whole coil of height l + s at current density J, per turn.
double coil_current(double J, double g, double c, double l, double s, double N) {
  return (l + s) * (g - c) * J / N;
}

// (T5.12) = (T5.11) x (T5.10).
double coil_voltage(double rho, double N, double J, double r, double g) {
  return 2.0 * pi * rho * N * J * (r + 0.5 * g);
}

// (T5.13) = (T5.11) x (T5.12).
double coil_power(double rho, double J, double r, double g, double c, double l, double s) {
  return 2.0 * pi * rho * J * J * (r + 0.5 * g) * (g - c) * (l + s);
}

// (T5.14): (T5.4) solved for r, g = G / B_g by (T5.15) with G = -mu0 H_m l_m > 0, so
// (g - c) B_g = G - c B_g.
double core_radius(const CircuitSpec& spec, const DesignVariables& v) {
  const double G = -mu0 * spec.H_m * v.l_m;
  return spec.F / (2.0 * pi * v.l * v.J * (G - spec.c * v.B_g)) - 0.5 * G / v.B_g;
}

// (T5.16): (T5.6) solved for r_m^2 with r from (T5.14):
// r_m^2 = 2 l B_g r / B_m = B_g F / (pi B_m J (G - c B_g)) - l G / B_m.
double magnet_radius_squared(const CircuitSpec& spec, const DesignVariables& v) {
  const double G = -mu0 * spec.H_m * v.l_m;
  const double D = G - spec.c * v.B_g;
  return (v.B_g * spec.F - pi * v.l * G * v.J * D) / (pi * spec.B_m * v.J * D);
}

// (T5.17): (r + g/2)(g - c) = F / (2 pi l J B_g) from (T5.4), into (T5.13).
double power_from_force(double rho, double J, double F, double l, double s, double B_g) {
  return rho * J * F * (l + s) / (l * B_g);
}

// Paper (14) as printed: c where (T5.14) has c B_g.
double core_radius_as_printed(const CircuitSpec& spec, const DesignVariables& v) {
  const double Hl = spec.H_m * v.l_m * mu0;
  return (v.B_g * spec.F + pi * Hl * (-Hl - spec.c) * v.l * v.J) /
         (2.0 * pi * (-Hl - spec.c) * v.l * v.J * v.B_g);
}

// Paper (16) as printed: c where (T5.16) has c B_g, and no l in the second numerator term.
double magnet_radius_squared_as_printed(const CircuitSpec& spec, const DesignVariables& v) {
  const double Hl = spec.H_m * v.l_m * mu0;
  return (v.B_g * spec.F + pi * Hl * v.J * (-Hl - spec.c)) / (pi * spec.B_m * v.J * (-Hl - spec.c));
}

// (T5.19) violation = max(0, P/P_max - 1) + max(0, (r_m - r)/L0)
//                   + [r_m <= 0] (1 + max(0, -r/L0)) + [g <= c] (1 + (c - g)/L0),  L0 = 1 mm.
// The strict inequalities (0 < r_m, g - c > 0) cost at least 1 when violated, so that no
// undefined design can pass the constraint tolerance; the proportional part leads the search
// back. Designs with a variable <= 0 (only at Table 1's lower bounds) get violation 1e6.
CircuitDesign evaluate_circuit(const CircuitSpec& spec, const DesignVariables& v) {
  CircuitDesign d;
  d.var = v;
  constexpr double L0 = constraint_length_scale;
  if (!(v.B_g > 0 && v.J > 0 && v.l_m > 0 && v.l > 0)) {
    d.violation = 1e6;
    return d;
  }
  d.g = gap_from_ampere(spec.H_m, v.l_m, v.B_g);
  d.P = power_from_force(spec.rho, v.J, spec.F, v.l, spec.s, v.B_g);
  d.c_g6_W = d.P - spec.P_max;
  d.c_g8_mm = (spec.c - d.g) / L0;
  double viol = std::max(0.0, d.P / spec.P_max - 1.0);
  if (!(d.g > spec.c)) {
    d.violation = viol + 1.0 + d.c_g8_mm;
    return d;
  }
  d.r = core_radius(spec, v);
  const double rm2 = 2.0 * v.l * v.B_g * d.r / spec.B_m;  // (T5.6) with r from (T5.14)
  d.r_m = rm2 > 0 ? std::sqrt(rm2) : 0.0;
  d.c_g7_mm = (d.r_m - d.r) / L0;
  d.c_g7r_mm = -d.r_m / L0;
  viol += std::max(0.0, d.c_g7_mm);
  if (!(d.r_m > 0)) {
    d.violation = viol + 1.0 + std::max(0.0, -d.r / L0);
    return d;
  }
  d.defined = true;
  d.F = lorentz_force(d.r, d.g, v.l, spec.c, v.J, v.B_g);
  d.i_w = coil_current(v.J, d.g, spec.c, v.l, spec.s, spec.N);
  d.R = coil_resistance(spec.rho, spec.N, d.r, d.g, spec.c, v.l, spec.s);
  d.V = coil_voltage(spec.rho, spec.N, v.J, d.r, d.g);
  d.Phi = spec.B_m * pi * d.r_m * d.r_m;
  d.violation = viol;
  return d;
}

double MagnetLine::Hc() const { return Br / (mu0 * mu_r); }

// (T5.18) E = -B H = -(B_r + mu0 mu_r H) H; dE/dH = -B_r - 2 mu0 mu_r H = 0 -> H = -Hc/2, B = B_r/2.
WorkingPoint max_energy_point(const MagnetLine& line) { return {-0.5 * line.Hc(), 0.5 * line.Br}; }

// (T5.28): (T5.5) H_m = -g B_g / (mu0 l_m), (T5.6) B_m = 2 r l B_g / r_m^2 and the line
// B_m = B_r + mu0 mu_r H_m give B_g (2 r l / r_m^2 + mu_r g / l_m) = B_r.
ForwardResult forward_circuit(const CircuitSpec& spec, const MagnetLine& line,
                              const CircuitGeometry& geo) {
  ForwardResult fr;
  const double k = 2.0 * geo.r * geo.l / (geo.r_m * geo.r_m);
  fr.B_g = line.Br / (k + line.mu_r * geo.g / geo.l_m);
  fr.H_m = magnet_field_from_ampere(geo.g, geo.l_m, fr.B_g);
  fr.B_m = k * fr.B_g;
  fr.permeance_coefficient = (geo.l_m / geo.g) * k;
  fr.F = lorentz_force(geo.r, geo.g, geo.l, spec.c, geo.J, fr.B_g);
  fr.P = coil_power(spec.rho, geo.J, geo.r, geo.g, spec.c, geo.l, spec.s);
  fr.i_w = coil_current(geo.J, geo.g, spec.c, geo.l, spec.s, spec.N);
  fr.R = coil_resistance(spec.rho, spec.N, geo.r, geo.g, spec.c, geo.l, spec.s);
  fr.V = coil_voltage(spec.rho, spec.N, geo.J, geo.r, geo.g);
  return fr;
}

}  // namespace vca::design
