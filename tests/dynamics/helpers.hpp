#pragma once
// Shared set-ups for the dynamics tests.
#include <vca/dynamics/params.hpp>
#include <vca/dynamics/tables.hpp>

namespace vca::dynamics::test {

/// A smooth synthetic K(x), L(x) table over [0, 65] mm in the range an FEA sweep gives:
/// K = 5.77 (1 - 0.2 u^2) N/A, L = 10 + 5 x/65mm mH (u = (x - 32.5 mm)/32.5 mm), 1 mm spacing.
inline ActuatorTables synthetic_tables() {
  std::vector<double> x, K, L;
  for (int i = 0; i <= 65; ++i) {
    const double xm = i * 1e-3, u = (i - 32.5) / 32.5;
    x.push_back(xm);
    K.push_back(5.77 * (1 - 0.2 * u * u));
    L.push_back(10e-3 + 5e-3 * xm / 0.065);
  }
  return ActuatorTables::from_columns("synthetic", x, K, L, "L_inc_mH");
}

/// Plant parameters that make (17) exactly the paper's identified
///   G(s) = 18726.56 / (s^2 + 18.3664 s + 103.1781)  [mm/V]
/// with m = 523.8 g and the 1.7 A/V amplifier: c = 18.3664 m, k_s = 103.1781 m,
/// K = 18.72656 m / 1.7 N/A (G's numerator is 1.7 K/m in m/(V s^2), i.e. 18726.56 in mm).
inline constexpr double kG_num_mm = 18726.56, kG_a1 = 18.3664, kG_a0 = 103.1781;
inline DynamicsParams gs_matched_params() {
  DynamicsParams p = DynamicsParams::paper_defaults();
  p.mech.c = kG_a1 * p.mech.m;
  p.mech.k_s = kG_a0 * p.mech.m;
  p.mech.x_min = -1.0;  // stops far away: the linear plant
  p.mech.x_max = 1.0;
  p.thermal.enabled = false;
  p.amp.model = AmplifierModel::Ideal;
  return p;
}
inline double gs_matched_K(const DynamicsParams& p) { return kG_num_mm * 1e-3 * p.mech.m / 1.7; }

}  // namespace vca::dynamics::test
