#pragma once
// Solver settings and their case-file section [solver] (docs/case-format.md, "## [solver]").
#include <vca/mesh/case_file.hpp>
#include <vca/solver/newton.hpp>
#include <vca/solver/sparse_cholesky.hpp>

namespace vca::solver {

struct SolverOptions {
  /// Element order to mesh with (1 or 2); 0 = the case's [mesh] order (default 2). The solve
  /// itself uses the order of the mesh it is given; drivers (vca solve, sweeps) apply this with
  /// apply_order() before meshing.
  int order = 0;
  /// Quadrature degree; 0 = automatic: 2 for P1 (3 points), 4 for P2 (6 points) (T2.9).
  int quadrature_degree = 0;
  NewtonOptions newton;
  FactorMethod factorization = FactorMethod::Auto;
};

/// Set the problem's mesh order from options.order when that is given (non-zero).
void apply_order(const SolverOptions& options, mesh::Problem& problem);

/// The rule degree actually used for element order @p order.
int effective_quadrature_degree(const SolverOptions& options, int order);

/// Read the optional [solver] section of a case (strict: unknown keys are errors, exit 2).
/// Keys: order, quadrature_degree, max_newton_iterations, residual_tol, update_tol, line_search,
/// factorization ("auto" | "simplicial" | "supernodal").
SolverOptions parse_solver_options(const mesh::Case& c);

}  // namespace vca::solver
