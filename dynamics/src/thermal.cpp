#include <vca/dynamics/thermal.hpp>

#include <cmath>

#include <fmt/format.h>

#include <vca/common/constants.hpp>
#include <vca/common/error.hpp>

namespace vca::dynamics {

// Incropera, DeWitt, Bergman, Lavine, "Fundamentals of Heat and Mass Transfer", Wiley,
// Appendix A, Table A.4 (air at 1 atm), rows 250-500 K, as in ../shared/data/air_properties.csv.
const std::array<AirRow, 6>& air_table() {
  static const std::array<AirRow, 6> rows{{
      {250, 1.144e-05, 0.0223, 1.59e-05, 0.720},
      {300, 1.589e-05, 0.0263, 2.25e-05, 0.707},
      {350, 2.092e-05, 0.0300, 2.99e-05, 0.700},
      {400, 2.641e-05, 0.0338, 3.83e-05, 0.690},
      {450, 3.239e-05, 0.0373, 4.72e-05, 0.686},
      {500, 3.879e-05, 0.0407, 5.67e-05, 0.684},
  }};
  return rows;
}

AirProperties air_properties(double T_K) {
  const auto& t = air_table();
  if (!(T_K >= t.front().T_K && T_K <= t.back().T_K))
    throw common::SolverError(fmt::format(
        "film temperature {:.1f} K ({:.1f} C) is outside the air-property table ({}-{} K): the "
        "coil is far hotter (or colder) than the model's data cover",
        T_K, T_K - 273.15, t.front().T_K, t.back().T_K));
  std::size_t i = 0;
  while (i + 2 < t.size() && T_K > t[i + 1].T_K) ++i;
  const double w = (T_K - t[i].T_K) / (t[i + 1].T_K - t[i].T_K);
  auto lerp = [w](double a, double b) { return a + w * (b - a); };
  return {lerp(t[i].k_W_mK, t[i + 1].k_W_mK), lerp(t[i].nu_m2_s, t[i + 1].nu_m2_s),
          lerp(t[i].alpha_m2_s, t[i + 1].alpha_m2_s), lerp(t[i].Pr, t[i + 1].Pr)};
}

double churchill_chu_nusselt(double Ra, double Pr) {
  const double den = std::pow(1.0 + std::pow(0.559 / Pr, 9.0 / 16.0), 8.0 / 27.0);
  const double s = 0.6 + 0.387 * std::cbrt(std::sqrt(Ra)) / den;  // Ra^(1/6)
  return s * s;
}

double coil_resistance(const ThermalParams& p, double T_c) {
  return p.R0 * (1.0 + p.alpha_R * (T_c - p.T_ref));
}

// (28)-(32): film temperature, beta = 1/T_f (ideal gas), Rayleigh number on |T_c - T_inf|
// (the correlation is symmetric in the sign of the temperature difference), h = k Nu / D.
double convection_coefficient(const ThermalParams& p, double T_c) {
  const double T_f = 0.5 * (T_c + p.T_inf);
  const AirProperties air = air_properties(T_f);
  const double beta = 1.0 / T_f;
  const double Ra = common::constants::g_n * beta * std::abs(T_c - p.T_inf) * p.D * p.D * p.D /
                    (air.alpha * air.nu);
  return air.k / p.D * churchill_chu_nusselt(Ra, air.Pr);
}

// d/dT_c of (28)-(32), times DT = T_c - T_inf (T_f = (T_c + T_inf)/2, dT_f/dT_c = 1/2):
//   DT dln(Ra)/dT_c = 1 - DT (1/T_f + alpha'/alpha + nu'/nu)/2
//   dln(den)/dPr = -(8/27)(9/16) a/((1 + a) Pr),  a = (0.559/Pr)^(9/16)
//   Nu = s^2, s = 0.6 + 0.387 Ra^(1/6)/den:  DT ds/dT = (s - 0.6) (DT dlnRa/6 - DT dln(den))
//   h = k Nu / D:  DT dh/dT = (DT k'/2 Nu + 2 k s DT ds/dT) / D    (' = d/dT_f, per table row)
double convection_coefficient(const ThermalParams& p, double T_c, double& DT_dh_dT) {
  const double T_f = 0.5 * (T_c + p.T_inf);
  const AirProperties air = air_properties(T_f);  // throws outside the table
  const auto& t = air_table();
  std::size_t i = 0;
  while (i + 2 < t.size() && T_f > t[i + 1].T_K) ++i;
  const double dTr = t[i + 1].T_K - t[i].T_K;
  const double dk = (t[i + 1].k_W_mK - t[i].k_W_mK) / dTr, dnu = (t[i + 1].nu_m2_s - t[i].nu_m2_s) / dTr;
  const double dal = (t[i + 1].alpha_m2_s - t[i].alpha_m2_s) / dTr, dPr = (t[i + 1].Pr - t[i].Pr) / dTr;
  const double beta = 1.0 / T_f;
  const double DT = T_c - p.T_inf;
  const double Ra = common::constants::g_n * beta * std::abs(DT) * p.D * p.D * p.D / (air.alpha * air.nu);
  // churchill_chu_nusselt(Ra, Pr), written out to keep its intermediate values (same operations).
  const double a = std::pow(0.559 / air.Pr, 9.0 / 16.0);
  const double den = std::pow(1.0 + a, 8.0 / 27.0);
  const double s = 0.6 + 0.387 * std::cbrt(std::sqrt(Ra)) / den;
  const double Nu = s * s;
  const double h = air.k / p.D * Nu;
  const double DT_dlnRa = 1.0 - 0.5 * DT * (beta + dal / air.alpha + dnu / air.nu);
  const double DT_dlnden = -(8.0 / 27.0) * (9.0 / 16.0) * a / ((1.0 + a) * air.Pr) * 0.5 * dPr * DT;
  const double DT_ds = (s - 0.6) * (DT_dlnRa / 6.0 - DT_dlnden);
  DT_dh_dT = (0.5 * dk * DT * Nu + 2.0 * air.k * s * DT_ds) / p.D;
  return h;
}

// g = ln den = (8/27) ln(1 + a), a = (0.559/Pr)^(9/16):
//   g'  = -(1/6) a / (Pr (1 + a))
//   g'' = (1/6) ((9/16) a/(1 + a)^2 + a/(1 + a)) / Pr^2
//   den(Pr_0 + d) = den_0 (1 + g' d + (g'^2 + g'') d^2/2) + O(d^3)
double PrandtlFactor::operator()(double Pr) {
  const double d = Pr - Pr0_;
  if (std::abs(d) <= 1e-6 * Pr0_) return den0_ * (1.0 + d * (g1_ + 0.5 * g2_ * d));
  const double a = std::pow(0.559 / Pr, 9.0 / 16.0);
  den0_ = std::pow(1.0 + a, 8.0 / 27.0);
  const double u = a / (1.0 + a);
  g1_ = -u / (6.0 * Pr);
  g2_ = g1_ * g1_ + ((9.0 / 16.0) * u / (1.0 + a) + u) / (6.0 * Pr * Pr);
  Pr0_ = Pr;
  return den0_;
}

double SixthRoot::operator()(double Ra) {
  const double d = Ra - Ra0_;
  if (std::abs(d) <= 1e-6 * Ra0_) {
    const double e = d / Ra0_;
    return r0_ * (1.0 + e * (1.0 / 6.0 - (5.0 / 72.0) * e));
  }
  r0_ = std::cbrt(std::sqrt(Ra));
  Ra0_ = Ra;
  return r0_;
}

double convection_coefficient(const ThermalParams& p, double T_c, ConvectionMemo& memo) {
  const double T_f = 0.5 * (T_c + p.T_inf);
  const AirProperties air = air_properties(T_f);
  const double beta = 1.0 / T_f;
  const double Ra = common::constants::g_n * beta * std::abs(T_c - p.T_inf) * p.D * p.D * p.D /
                    (air.alpha * air.nu);
  const double s = 0.6 + 0.387 * memo.root(Ra) / memo.den(air.Pr);
  return air.k / p.D * (s * s);
}

// (33) corrected: the exposed lateral area pi D x of the coil, not the printed pi D^2 x / 4
// (a volume). docs/theory.md (T6.14).
double convective_heat(const ThermalParams& p, double T_c, double x) {
  const double A = common::constants::pi * p.D * std::max(0.0, x + p.x_offset);
  if (A == 0.0) return 0.0;
  return convection_coefficient(p, T_c) * A * (T_c - p.T_inf);
}

}  // namespace vca::dynamics
