#pragma once
// Coil thermal model, paper section 5.4, eq. (25)-(34).                 docs/theory.md (T6.9)-(T6.15)
//   C_T dT_c/dt = R(T_c) I^2 - (T_c - T_inf) / R_T(T_c, x)
//   R_T = 1 / (h A),  A = pi D (x + x_offset)   (exposed lateral area; the printed (33) is a volume)
//   h = k Nu_D / D,   Nu_D = Churchill-Chu (31) with Ra_D = g beta |T_c - T_inf| D^3 / (alpha nu)
//   beta = 1 / T_f,   T_f = (T_c + T_inf) / 2   [K]
//   R = R0 (1 + alpha_R (T_c - T_ref))   (34)
#include <array>

namespace vca::dynamics {

/// Dry air at 1 atm, interpolated linearly in T between the rows of Incropera et al.,
/// "Fundamentals of Heat and Mass Transfer", Table A.4 (250-500 K; copy with its source in
/// cases/materials/air_properties.csv). Outside the table a SolverError is thrown.
struct AirProperties {
  double k;      ///< thermal conductivity [W/(m K)]
  double nu;     ///< kinematic viscosity [m^2/s]
  double alpha;  ///< thermal diffusivity [m^2/s]
  double Pr;     ///< Prandtl number [-]
};
AirProperties air_properties(double T_K);
/// The compiled-in rows (T_K, nu, k, alpha, Pr), for the test that compares them with the CSV.
struct AirRow {
  double T_K, nu_m2_s, k_W_mK, alpha_m2_s, Pr;
};
const std::array<AirRow, 6>& air_table();

/// Average Nusselt number of an isothermal horizontal cylinder, Churchill & Chu (1975) as the
/// paper's (31): Nu = {0.6 + 0.387 Ra^(1/6) / [1 + (0.559/Pr)^(9/16)]^(8/27)}^2 (valid Ra <= 1e12).
double churchill_chu_nusselt(double Ra, double Pr);

struct ThermalParams {
  double C_T = 83.098;     ///< coil thermal capacitance [J/K] (Table 4)
  double R0 = 7.5;         ///< coil resistance at T_ref [ohm] (Table 4)
  double alpha_R = 0.004041;  ///< temperature coefficient of resistance [1/K] (Table 4)
  double T_ref = 298.15;   ///< temperature at which R = R0 [K] (the paper: the initial one)
  double T_inf = 298.15;   ///< ambient [K]
  double D = 38e-3;        ///< coil (outer) diameter [m]
  double x_offset = 0.0;   ///< exposed length at x = 0 [m] (A = pi D (x + x_offset))
  bool enabled = true;     ///< false: T_c stays at its initial value (R constant)
};

/// R(T) of (34) [ohm].
double coil_resistance(const ThermalParams& p, double T_c);
/// Heat flow from the coil to the air [W] at coil temperature @p T_c [K] and position @p x [m]:
/// q = h(T_c) A(x) (T_c - T_inf). Continuous and C^1 in T_c (q ~ |dT|^(7/6) sign(dT) near 0).
double convective_heat(const ThermalParams& p, double T_c, double x);
/// The Prandtl-number factor of the Churchill-Chu correlation (31),
/// den(Pr) = (1 + (0.559/Pr)^(9/16))^(8/27), without its two pow() calls on nearly every call:
/// exact at a reference Pr_0 and a second-order Taylor expansion in d = Pr - Pr_0 while
/// |d| <= 1e-6 Pr_0 (the remainder is O((d/Pr)^3) < 1e-18 relative, below the rounding of the
/// exact formula); farther away Pr_0 moves to Pr. Pr follows the film temperature, which changes
/// by far less than that over an integration step, so pow() runs about once per 0.01 K of coil
/// temperature. Deterministic (the result depends on the call sequence only below 1 ulp).
class PrandtlFactor {
 public:
  double operator()(double Pr);

 private:
  double Pr0_ = -1, den0_ = 0, g1_ = 0, g2_ = 0;  // den, (ln den)', ((ln den)')^2 + (ln den)''
};

/// Ra^(1/6) of (31) the same way: exact (cbrt(sqrt(Ra))) at Ra_0, and
/// r_0 (1 + e/6 - (5/72) e^2), e = (Ra - Ra_0)/Ra_0, while |e| <= 1e-6 (remainder
/// (55/1296) e^3 < 1e-19 relative); Ra = 0 is always exact.
class SixthRoot {
 public:
  double operator()(double Ra);

 private:
  double Ra0_ = -1, r0_ = 0;
};

/// The two memoised factors of one convection correlation (one per simulation: not shared).
struct ConvectionMemo {
  PrandtlFactor den;
  SixthRoot root;
};

/// Convection coefficient h [W/(m^2 K)] (32).
double convection_coefficient(const ThermalParams& p, double T_c);
/// The same with den(Pr) and Ra^(1/6) from @p memo (equal to the above within 1 ulp).
double convection_coefficient(const ThermalParams& p, double T_c, ConvectionMemo& memo);
/// The same h [W/(m^2 K)] (bit for bit) and, in @p DT_dh_dT, (T_c - T_inf) dh/dT_c [W/(m^2 K)]
/// differentiated analytically through (28)-(32) and the table interpolation (finite at
/// T_c = T_inf, where dh/dT itself is infinite).
double convection_coefficient(const ThermalParams& p, double T_c, double& DT_dh_dT);

}  // namespace vca::dynamics
