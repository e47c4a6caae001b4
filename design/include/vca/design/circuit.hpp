#pragma once
// The paper's analytic magnetic circuit of the CVCA (section 2.1, eqs. (1)-(16)), re-derived in
// docs/theory.md section 5 as (T5.1)-(T5.16). Ideal iron (mu -> infinity), no leakage, no
// fringing. SI units throughout: m, T, A/m, A/m^2, N, W, V, A, ohm.
namespace vca::design {

/// The fixed parameters of the optimisation (paper constraints g1-g6 and section 2.1 data).
struct CircuitSpec {
  double H_m = -477.5e3;  ///< magnet working field [A/m] (g1; negative in the 2nd quadrant)
  double B_m = 0.65;      ///< magnet working flux density [T] (g2)
  double F = 15.0;        ///< required force [N] (g3)
  double s = 65e-3;       ///< stroke [m] (g4)
  double c = 2e-3;        ///< radial clearance of the coil in the gap [m] (g5)
  double P_max = 40.0;    ///< electrical power limit [W] (g6)
  double N = 710;         ///< turns of the coil [-] (for i_w, V, R; F and P do not depend on N)
  double rho = 1.68e-8;   ///< coil resistivity [ohm m] (copper, paper section 2.1)
};

/// The design variables of Table 1.
struct DesignVariables {
  double B_g = 0;  ///< air-gap flux density [T]
  double J = 0;    ///< coil current density [A/m^2]
  double l_m = 0;  ///< magnet length [m]
  double l = 0;    ///< pole-piece thickness = length over which flux crosses the gap [m]
};

// ---- The equations, one function each (paper number, theory.md tag) -------------------------

/// (T5.4) = paper (4): F = 2 pi (r + g/2) l (g - c) J B_g [N].
double lorentz_force(double r, double g, double l, double c, double J, double B_g);
/// (T5.5) = paper (5), solved for g = paper (15): g = -mu0 H_m l_m / B_g [m].
double gap_from_ampere(double H_m, double l_m, double B_g);
/// (T5.5) = paper (5): H_m = -g B_g / (mu0 l_m) [A/m].
double magnet_field_from_ampere(double g, double l_m, double B_g);
/// (T5.6) = paper (6): B_m = 2 r l B_g / r_m^2 [T].
double magnet_flux_density_from_gauss(double r, double l, double r_m, double B_g);
/// (T5.10) = paper (10): R = 2 pi rho N^2 (r + g/2) / ((g - c)(l + s)) [ohm].
double coil_resistance(double rho, double N, double r, double g, double c, double l, double s);
/// (T5.11) = paper (11): i_w = (l + s)(g - c) J / N [A].
double coil_current(double J, double g, double c, double l, double s, double N);
/// (T5.12) = paper (12): V = i_w R = 2 pi rho N J (r + g/2) [V].
double coil_voltage(double rho, double N, double J, double r, double g);
/// (T5.13) = paper (13) corrected (d -> c): P = 2 pi rho J^2 (r + g/2)(g - c)(l + s) [W].
double coil_power(double rho, double J, double r, double g, double c, double l, double s);
/// (T5.14) = paper (14) corrected: r = F / (2 pi l J (g - c) B_g) - g/2, with g from (T5.15):
///   r = F / (2 pi l J (-mu0 H_m l_m - c B_g)) + mu0 H_m l_m / (2 B_g) [m].
double core_radius(const CircuitSpec& spec, const DesignVariables& v);
/// (T5.16) = paper (16) corrected: r_m^2 = 2 r l B_g / B_m, i.e.
///   r_m^2 = [B_g F + pi l mu0 H_m l_m J (-mu0 H_m l_m - c B_g)] / [pi B_m J (-mu0 H_m l_m - c B_g)].
/// Returns r_m^2 [m^2] (negative when the design is impossible).
double magnet_radius_squared(const CircuitSpec& spec, const DesignVariables& v);
/// (T5.17) P from (T5.13) and (T5.4): P = rho J F (l + s) / (l B_g) [W] (independent of r, g).
double power_from_force(double rho, double J, double F, double l, double s, double B_g);

/// The paper's printed (14) and (16), kept to document the discrepancies (docs/theory.md 5.3):
/// they equal (T5.14)/(T5.16) only if B_g = 1 T (and, for (16), l = 1 m).
double core_radius_as_printed(const CircuitSpec& spec, const DesignVariables& v);
double magnet_radius_squared_as_printed(const CircuitSpec& spec, const DesignVariables& v);

// ---- One design evaluated --------------------------------------------------------------------

/// Normalisation length of the geometric constraints: 1 mm, so that a violation of 1 means
/// "1 mm wrong" (the power constraint is relative to P_max).
inline constexpr double constraint_length_scale = 1e-3;

/// A design evaluated by the inverse model: objectives (r, g, r_m), electrical quantities and
/// the constraints of the paper in the form c_j <= 0.
struct CircuitDesign {
  DesignVariables var;
  bool defined = false;  ///< false: g <= c, r <= 0 or a variable <= 0 (the model has no answer)
  double g = 0, r = 0, r_m = 0;  ///< objectives [m]
  double F = 0;                  ///< (T5.4) recomputed from r, g [N] (= spec.F when defined)
  double P = 0, i_w = 0, V = 0, R = 0;
  double Phi = 0;                ///< magnet flux B_m pi r_m^2 [Wb]
  // Constraints as values that must be <= 0 (physical units):
  double c_g6_W = 0;    ///< P - P_max [W]
  double c_g7_mm = 0;   ///< r_m - r [mm]
  double c_g7r_mm = 0;  ///< -r_m [mm] (0 < r_m; strict)
  double c_g8_mm = 0;   ///< c - g [mm] (g - c > 0; strict)
  double violation = 0; ///< sum of normalised positive parts (T5.19)
};

/// Evaluate the inverse model (T5.14)-(T5.19) at @p v.
CircuitDesign evaluate_circuit(const CircuitSpec& spec, const DesignVariables& v);

// ---- Forward model: a given geometry on the magnet's own demagnetisation line ---------------

/// A straight second-quadrant demagnetisation line B = B_r + mu0 mu_r H.
struct MagnetLine {
  double Br = 1.3;      ///< remanence [T]
  double mu_r = 1.0833; ///< recoil permeability [-]
  double Hc() const;    ///< normal coercivity Br / (mu0 mu_r) [A/m] (positive)
};

/// (T5.18) maximum-energy point of a straight line: d(-BH)/dH = 0 at H = -Hc/2, B = Br/2.
struct WorkingPoint {
  double H_m = 0;  ///< [A/m]
  double B_m = 0;  ///< [T]
};
WorkingPoint max_energy_point(const MagnetLine& line);

/// A built design: geometry and current density.
struct CircuitGeometry {
  double r = 0, g = 0, r_m = 0, l_m = 0, l = 0;  ///< [m]
  double J = 0;                                  ///< [A/m^2]
};

/// The geometry's state by (T5.4)-(T5.6), (T5.10)-(T5.13) with the magnet on @p line instead of
/// at an imposed working point (T5.28): B_g = B_r / (2 r l / r_m^2 + mu_r g / l_m).
struct ForwardResult {
  double B_g = 0, H_m = 0, B_m = 0, F = 0, P = 0, i_w = 0, V = 0, R = 0;
  double permeance_coefficient = 0;  ///< -B_m / (mu0 H_m) = (l_m / g)(2 r l / r_m^2)
};
ForwardResult forward_circuit(const CircuitSpec& spec, const MagnetLine& line,
                              const CircuitGeometry& geo);

}  // namespace vca::design
