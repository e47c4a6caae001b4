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
  const CircuitDesign d = evaluate_circuit(spec_, variables(x));
  f[0] = d.r;
  f[1] = d.g;
  f[2] = d.r_m;
  if (!d.defined) return d.violation;
  constexpr double L0 = constraint_length_scale;
  return d.violation + std::max(0.0, (d.r - limits_.r) / L0) + std::max(0.0, (d.g - limits_.g) / L0) +
         std::max(0.0, (d.r_m - limits_.r_m) / L0);
}

}  // namespace vca::design
