#include <vca/design/cvca_problem.hpp>

#include <algorithm>

namespace vca::design {

std::vector<double> CvcaProblem::lower() const {
  return {bounds_.B_g.lo, bounds_.J.lo, bounds_.l_m.lo, bounds_.l.lo};
}
std::vector<double> CvcaProblem::upper() const {
  return {bounds_.B_g.hi, bounds_.J.hi, bounds_.l_m.hi, bounds_.l.hi};
}

CircuitSpec corrected_spec(const CircuitSpec& spec, const ModelCorrection& c, const DesignVariables& v) {
  CircuitSpec out = spec;
  if (!c.identity() && v.B_g > 0 && v.l_m > 0 && v.l > 0)
    out.F = spec.F / c.force_factor(v.l, gap_from_ampere(spec.H_m, v.l_m, v.B_g));
  return out;
}

double CvcaProblem::evaluate(const double* x, double* f) const {
  double g[7];
  return evaluate_constraints(x, f, g);
}

// (T5.42) With a correction, the circuit is asked for F_N / k_F(q), q = l/g with g = G/B_g
// (T5.15) known before r: the FEA force is then k_F times the circuit's, i.e. F_N. The validity
// constraints (T5.43) l >= q_min g, l_m >= m_min s join the violation.
double CvcaProblem::evaluate_constraints(const double* x, double* f, double* g) const {
  const DesignVariables var = variables(x);
  double validity = 0;
  if (correction_.has_validity() && var.B_g > 0 && var.l_m > 0 && var.l > 0)
    validity = std::max((correction_.q_min * gap_from_ampere(spec_.H_m, var.l_m, var.B_g) - var.l),
                        (correction_.m_min * spec_.s - var.l_m)) / constraint_length_scale;
  const CircuitDesign d = evaluate_circuit(corrected_spec(spec_, correction_, var), var);
  f[0] = d.r;
  f[1] = d.g;
  f[2] = d.r_m;
  constexpr double L0 = constraint_length_scale;
  const double v = !d.defined ? d.violation
                              : d.violation + std::max(0.0, (d.r - limits_.r) / L0) +
                                    std::max(0.0, (d.g - limits_.g) / L0) + std::max(0.0, (d.r_m - limits_.r_m) / L0) +
                                    std::max(0.0, validity);
  if (!d.defined) {
    std::fill(g, g + n_constraints(), std::max(v, 1.0));
    return v;
  }
  g[0] = d.P / spec_.P_max - 1.0;
  g[1] = d.c_g7_mm;
  g[2] = d.c_g8_mm;
  g[3] = (d.r - limits_.r) / L0;
  g[4] = (d.g - limits_.g) / L0;
  g[5] = (d.r_m - limits_.r_m) / L0;
  if (correction_.has_validity()) g[6] = validity;
  return v;
}

}  // namespace vca::design
