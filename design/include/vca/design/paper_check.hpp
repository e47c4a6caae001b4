#pragma once
// What the paper's Table 3 design (r = 15, g = 5, r_m = 15, J = 6, l_m = 60, l = 6, in mm and
// A/mm^2) is consistent with: each of (T5.4), (T5.5), (T5.6) solved for the B_g it implies, the
// power (T5.13), and the forward circuit with the magnet on its own line (T5.28).
// docs/theory.md 5.3.
#include <vca/design/circuit.hpp>
#include <vca/design/cvca_problem.hpp>

namespace vca::design {

struct Table3Check {
  CircuitGeometry geo;          ///< Table 3 [m, A/m^2]
  double B_g_from_force = 0;    ///< (T5.4) with F = spec.F [T]
  double B_g_from_ampere = 0;   ///< (T5.5) with H_m = spec.H_m [T]
  double B_g_from_gauss = 0;    ///< (T5.6) with B_m = spec.B_m [T]
  double P = 0;                 ///< (T5.13) [W]
  double H_m_needed = 0;        ///< (T5.5): H_m that gives B_g_from_force [A/m]
  double B_m_needed = 0;        ///< (T5.6): B_m that gives B_g_from_force [T]
  double l_m_needed = 0;        ///< (T5.5): l_m that gives B_g_from_force at spec.H_m [m]
  double r_needed_for_rm_le_r = 0; ///< (T5.6)+(g7): r >= 2 l B_g / B_m at B_g_from_force [m]
  ForwardResult forward;        ///< (T5.28) at Table 3's J
  double front_r_at_g = 0;      ///< analytic front (T5.29): r = r_m at Table 3's g [m] (0 if none)
};

/// The paper's Table 3 geometry.
CircuitGeometry paper_table3();
Table3Check check_table3(const CircuitSpec& spec, const MagnetLine& line, const CvcaBounds& bounds);

}  // namespace vca::design
