#include <vca/dynamics/amplifier.hpp>

#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include <vca/common/constants.hpp>
#include <vca/common/error.hpp>

namespace vca::dynamics {

void AmplifierParams::validate(const std::string& file) const {
  const std::pair<const char*, double> v[] = {
      {"R1_ohm", R1}, {"R3_ohm", R3}, {"C2_pF", C2}, {"R5_ohm", R5}, {"R6_ohm", R6},
      {"C7_nF", C7},  {"R7_ohm", R7}, {"R8_ohm", R8}, {"R9_ohm", R9}, {"R10_ohm", R10},
      {"opamp_rail_V", opamp_rail}, {"power_rail_V", power_rail}, {"ideal_gain_A_per_V", ideal_gain}};
  for (const auto& [k, x] : v)
    if (!(x > 0) || !std::isfinite(x))
      throw common::InputError(file, std::string("dynamics.amplifier.") + k, 0,
                       fmt::format("must be a positive number (got {})", x));
}

std::complex<double> amplifier_transfer(const AmplifierParams& a, std::complex<double> s, double R,
                                        double L) {
  const std::complex<double> Z1 = a.R3 / (a.R3 * a.C2 * s + 1.0);          // (19)
  const std::complex<double> Z2 = (a.R6 * a.C7 * s + 1.0) / (a.C7 * s);    // (20)
  const std::complex<double> Zc = R + L * s;                               // (21)
  const double G = a.G();
  return (Z1 / (a.R1 * a.R5)) * (Z2 * (a.R7 + a.R8) * G) /
         (Z2 * a.R8 * G + Zc * (a.R7 + a.R8) + a.R7 * a.R8);               // (18)
}

double amplifier_bandwidth_Hz(const AmplifierParams& a, double R, double L) {
  const double H0 = a.dc_gain();
  const double target = H0 / std::sqrt(2.0);
  auto mag = [&](double f) { return std::abs(amplifier_transfer(a, {0.0, 2 * common::constants::pi * f}, R, L)); };
  double lo = 1.0, hi = 1.0;
  while (mag(hi) > target) {
    lo = hi;
    hi *= 1.25;
    if (hi > 1e9) return hi;
  }
  for (int it = 0; it < 200 && hi - lo > 1e-9 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (mag(mid) > target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// Ideal op-amp laws (docs/theory.md (T6.3)). Linear mode: stage 2's inverting node at 0 V,
//   V_A = I R7 R8/(R7+R8),  i_f = -(V1/R5 + V_A/R7),  V2 = R6 i_f + v_C7.
// Saturated mode (|V2| would exceed the rail): V2 = +-rail and the node voltage V_n follows from
//   (V1 - V_n)/R5 + (V_A - V_n)/R7 + i_f = 0,  i_f = (V2 - V_n - v_C7)/R6,
//   I = V_A/R8 + (V_A - V_n)/R7.
// Both modes agree at |V2| = rail (V_n = 0 there), so the right-hand side is continuous.
AmplifierNodes solve_amplifier(const AmplifierParams& a, double V1, double vC7, double I) {
  AmplifierNodes n{};
  const double GA = 1.0 / a.R8 + 1.0 / a.R7;
  n.V_A = I / GA;
  n.i_f = -(V1 / a.R5 + n.V_A / a.R7);
  n.V2 = a.R6 * n.i_f + vC7;
  n.stage2_saturated = false;
  if (std::abs(n.V2) > a.opamp_rail) {
    n.stage2_saturated = true;
    n.V2 = std::copysign(a.opamp_rail, n.V2);
    // Substitute V_A = (I + V_n/R7)/GA into the node equation and solve for V_n.
    const double coef = -1.0 / a.R5 + 1.0 / (a.R7 * a.R7 * GA) - 1.0 / a.R7 - 1.0 / a.R6;
    const double rhs = V1 / a.R5 + I / (a.R7 * GA) + (n.V2 - vC7) / a.R6;
    const double Vn = -rhs / coef;
    n.V_A = (I + Vn / a.R7) / GA;
    n.i_f = (n.V2 - Vn - vC7) / a.R6;
  }
  const double Vo = a.G() * n.V2;
  n.power_saturated = std::abs(Vo) > a.power_rail;
  n.V_o = n.power_saturated ? std::copysign(a.power_rail, Vo) : Vo;
  return n;
}

}  // namespace vca::dynamics
