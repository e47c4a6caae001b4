#pragma once
// Solver settings (the case file's [solver], read by vca_casefile; docs/case-format.md).
#include <vca/mesh/problem.hpp>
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

}  // namespace vca::solver
