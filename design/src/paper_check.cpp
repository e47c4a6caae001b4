#include <vca/design/paper_check.hpp>

#include <vca/common/constants.hpp>
#include <vca/design/cvca_front.hpp>

namespace vca::design {

CircuitGeometry paper_table3() { return {15e-3, 5e-3, 15e-3, 60e-3, 6e-3, 6e6}; }

Table3Check check_table3(const CircuitSpec& spec, const MagnetLine& line, const CvcaBounds& bounds) {
  using common::constants::mu0;
  Table3Check t;
  t.geo = paper_table3();
  const auto& q = t.geo;
  // (T5.4) is linear in B_g: F = k B_g.
  t.B_g_from_force = spec.F / lorentz_force(q.r, q.g, q.l, spec.c, q.J, 1.0);
  t.B_g_from_ampere = -mu0 * spec.H_m * q.l_m / q.g;
  t.B_g_from_gauss = spec.B_m * q.r_m * q.r_m / (2.0 * q.r * q.l);
  t.P = coil_power(spec.rho, q.J, q.r, q.g, spec.c, q.l, spec.s);
  t.H_m_needed = magnet_field_from_ampere(q.g, q.l_m, t.B_g_from_force);
  t.B_m_needed = magnet_flux_density_from_gauss(q.r, q.l, q.r_m, t.B_g_from_force);
  t.l_m_needed = -q.g * t.B_g_from_force / (mu0 * spec.H_m);
  t.r_needed_for_rm_le_r = 2.0 * q.l * t.B_g_from_force / spec.B_m;
  t.forward = forward_circuit(spec, line, q);
  if (const auto fp = cvca_front_point(spec, bounds, q.g)) t.front_r_at_g = fp->r;
  return t;
}

}  // namespace vca::design
