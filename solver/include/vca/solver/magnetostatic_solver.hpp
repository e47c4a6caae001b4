#pragma once
// Nonlinear axisymmetric magnetostatic solver: the public entry point of vca::solver.
// docs/theory.md section 2. Weak form (T2.12), Newton (T2.23)-(T2.25), CHOLMOD.
//
//   Find A (A = 0 on the axis, A = g on the outer boundary) such that for all v
//     R(A; v) = int H(B(A)) . B(v) dV - int J v dV = 0,   dV = 2 pi r dr dz,
//   with H = nu(|B|^2) B (iron), nu B (linear), nu_m (B - Br d) (magnets), N B (shell).
//
// Usage (one configuration):
//   Solution s = vca::solver::solve(problem, mesh, options);
// Usage (a sweep on a fixed mesh: coil windows/currents change, nothing else):
//   MagnetostaticSolver solver(problem_at(x0), mesh, options);   // geometry, pattern, analysis
//   Solution s0 = solver.solve();
//   solver.set_sources(problem_at(x1));                          // new loads only
//   Solution s1 = solver.solve(&s0);                             // warm start, same symbolic
//   Eigen::VectorXd dA_dI = solver.incremental_response(0);      // L_inc, factor in hand
//   Eigen::VectorXd A_fr  = solver.frozen_response(s1, 0);       // L_app, frozen permeability
// Thread safety: an object holds all its mutable state (its own CHOLMOD common and factors);
// different objects may run concurrently on different threads. One object is not re-entrant.
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <vca/common/error.hpp>
#include <vca/mesh/problem.hpp>
#include <vca/mesh/tri_mesh.hpp>
#include <vca/solver/coil_quadrature.hpp>
#include <vca/solver/element_geometry.hpp>
#include <vca/solver/material_law.hpp>
#include <vca/solver/solution.hpp>
#include <vca/solver/solver_options.hpp>

namespace vca::solver {

/// Thrown when Newton does not converge; carries the iteration history.
class ConvergenceError : public common::SolverError {
 public:
  ConvergenceError(const std::string& what, std::vector<NewtonStep> history)
      : common::SolverError(what), history_(std::move(history)) {}
  const std::vector<NewtonStep>& history() const { return history_; }

 private:
  std::vector<NewtonStep> history_;
};

/// Wall-clock split of the last solve [s] (for the benchmark).
struct SolveTimings {
  double setup = 0;      ///< constructor: geometry, laws, dof map, pattern, symbolic analysis
  double assembly = 0;   ///< Jacobians and residuals
  double factorization = 0;
  double solve = 0;      ///< triangular solves
  double post = 0;       ///< energy, coenergy, mu_r per element
  int factorizations = 0;
  int residual_evaluations = 0;
};

class MagnetostaticSolver {
 public:
  /// @param problem coils, magnets, materials and boundary condition (Problem::finalise() done)
  /// @param mesh    must outlive the solver; its order (1 or 2) is the element order
  /// Throws InputError (materials) or SolverError (inverted element, CHOLMOD analysis failure).
  MagnetostaticSolver(const mesh::Problem& problem, const mesh::TriMesh& mesh, const SolverOptions& options = {});
  ~MagnetostaticSolver();
  MagnetostaticSolver(MagnetostaticSolver&&) noexcept;
  MagnetostaticSolver& operator=(MagnetostaticSolver&&) noexcept;

  /// Take the coils (current, window) and the uniform field B0 of @p problem; regions, materials
  /// and magnets must be those of the constructor's problem (throws InputError otherwise). The
  /// geometry, the sparsity pattern and the symbolic factorisation are kept.
  void set_sources(const mesh::Problem& problem);
  /// The mesh given to the constructor has moved nodes (the same topology, e.g. a virtual
  /// displacement of a body, T3.19): recompute the element geometry, the remanence and coil loads
  /// and the coil quadratures, and take the sources of @p problem (as set_sources); the sparsity
  /// pattern and the symbolic factorisation are kept. Throws SolverError for an inverted element.
  void update_geometry(const mesh::Problem& problem);
  /// Extra azimuthal current density J_phi = f(r, z) [A/m^2] on the whole mesh (manufactured
  /// solutions); integrated with the element rule. Empty function = none.
  void set_body_source(std::function<double(double r, double z)> f);

  /// Solve. @p initial_guess (same mesh): its A on free nodes is the starting point (Dirichlet
  /// values are always imposed from the current problem). Throws ConvergenceError when Newton does
  /// not converge and SolverError when the Jacobian is not positive definite (with diagnostics).
  Solution solve(const Solution* initial_guess = nullptr);

  /// dA/dI of coil @p coil at the operating point of the last solve: K_t^{-1} dF/dI with the
  /// Newton Jacobian's factor in hand (the one of the last Newton iteration; it differs from the
  /// Jacobian at the returned A by O(rtol_update)). Nodal, zero on constrained nodes [Wb/(m A)].
  /// L_inc = d psi / dI = N/A_c int 2 pi r (dA/dI) dA (T2.27). Throws SolverError without a solve.
  Eigen::VectorXd incremental_response(std::size_t coil);
  /// A per unit current of coil @p coil with the reluctivity frozen at each quadrature point at
  /// the operating point @p op (secant |H|/|B|), magnets and other sources off, homogeneous
  /// boundary values (T2.28): L_app = psi(A_frozen) / 1 A. Uses a second factor (its own symbolic
  /// analysis, done once per object).
  Eigen::VectorXd frozen_response(const Solution& op, std::size_t coil);
  /// x = K_t^{-1} b for a nodal load @p b (rows of constrained nodes ignored), homogeneous
  /// boundary values, with the factor of the last solve. Nodal result [b / (A/Wb)].
  Eigen::VectorXd solve_tangent(const Eigen::VectorXd& b);

  /// dF/dI of coil @p coil: F_i = N/A_c int_coil phi_i dV (nodal, all nodes) [1/m * m^3 / m^2].
  const Eigen::VectorXd& coil_unit_load(std::size_t coil) const;
  /// Quadrature over coil @p coil's cross-section (window clipped) for the current sources.
  const CoilQuadrature& coil_quadrature(std::size_t coil) const;
  const mesh::Problem& problem() const;
  const mesh::TriMesh& mesh() const;
  const std::vector<MaterialLaw>& laws() const;
  const GeometryCache& geometry() const;
  std::size_t dofs() const;
  /// Free-dof index of each node (-1 for constrained nodes).
  const std::vector<int>& dof_of_node() const;
  const SolveTimings& timings() const;
  /// The linear solver's description (method, nnz(L), ordering).
  std::string linear_solver_description() const;

  /// Energy W, coenergy W', B_max_iron and per-element nu / mu_r of a nodal field @p A [J, T].
  void evaluate_energies(const Eigen::VectorXd& A, Solution& out) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// One-shot solve: build a MagnetostaticSolver and solve.
Solution solve(const mesh::Problem& problem, const mesh::TriMesh& mesh, const SolverOptions& options = {},
               const Solution* initial_guess = nullptr);

}  // namespace vca::solver
