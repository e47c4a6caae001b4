#include <vca/solver/solver_options.hpp>

namespace vca::solver {

void apply_order(const SolverOptions& options, mesh::Problem& problem) {
  if (options.order != 0) problem.mesh.order = options.order;
}

int effective_quadrature_degree(const SolverOptions& options, int order) {
  if (options.quadrature_degree > 0) return options.quadrature_degree;
  return order == 1 ? 2 : 4;
}

}  // namespace vca::solver
