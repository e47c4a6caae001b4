#include <vca/design/cvca_problem.hpp>

#include <algorithm>

namespace vca::design {

std::vector<double> CvcaProblem::lower() const {
  return {bounds_.B_g.lo, bounds_.J.lo, bounds_.l_m.lo, bounds_.l.lo};
}
std::vector<double> CvcaProblem::upper() const {
  return {bounds_.B_g.hi, bounds_.J.hi, bounds_.l_m.hi, bounds_.l.hi};
}

double CvcaProblem::evaluate(const double* x, double* f) const {
  double g[6];
  return evaluate_constraints(x, f, g);
}

double CvcaProblem::evaluate_constraints(const double* x, double* f, double* g) const {
  const CircuitDesign d = evaluate_circuit(spec_, variables(x));
  f[0] = d.r;
  f[1] = d.g;
  f[2] = d.r_m;
  constexpr double L0 = constraint_length_scale;
  const double v = !d.defined ? d.violation
                              : d.violation + std::max(0.0, (d.r - limits_.r) / L0) +
                                    std::max(0.0, (d.g - limits_.g) / L0) + std::max(0.0, (d.r_m - limits_.r_m) / L0);
  if (!d.defined) {
    std::fill(g, g + 6, std::max(v, 1.0));
    return v;
  }
  g[0] = d.P / spec_.P_max - 1.0;
  g[1] = d.c_g7_mm;
  g[2] = d.c_g8_mm;
  g[3] = (d.r - limits_.r) / L0;
  g[4] = (d.g - limits_.g) / L0;
  g[5] = (d.r_m - limits_.r_m) / L0;
  return v;
}

}  // namespace vca::design
