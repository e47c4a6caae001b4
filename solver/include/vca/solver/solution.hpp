#pragma once
// The result of one magnetostatic solve (docs/theory.md section 2).
#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <vca/solver/newton.hpp>

namespace vca::solver {

struct Solution {
  int order = 2;                    ///< element order of the mesh (1 or 2)
  int quadrature_degree = 4;        ///< rule used for the element integrals (T2.9)
  std::size_t dofs = 0;             ///< free unknowns
  Eigen::VectorXd A;                ///< A_phi at every mesh node (incl. mid-nodes) [Wb/m]
  /// Per element: volume average of the secant reluctivity |H|/|B| over its quadrature points
  /// [m/H], and mu_r = nu0 / nu [-] (shell elements: the base material's value).
  std::vector<double> nu_element, mu_r_element;
  /// Status (NewtonOptions::error_on_nonconvergence = false): converged, else why not (no
  /// convergence, a Jacobian that is not positive definite, a non-finite load); A is then the
  /// last iterate and must not be used as an answer.
  bool converged = true;
  /// Not converged because the solver broke down (a Jacobian that is not positive definite, a
  /// non-finite load), not because Newton ran out of iterations.
  bool breakdown = false;
  std::string reason;
  std::vector<NewtonStep> history;  ///< one entry per Newton iteration
  int newton_iterations = 0;
  double final_residual = 0;        ///< |R| / |R_ref| at A (T2.25)
  /// W = int w dV and W' = int (B.H - w) dV over the whole mesh, full 360 deg [J] (T2.26).
  /// Shell elements contribute the energy of the exterior they represent.
  double energy_J = 0, coenergy_J = 0;
  /// Largest |B| at any quadrature point of an iron element (MaterialSpec::is_iron) [T]. This is a
  /// pointwise maximum: at re-entrant iron corners it grows with refinement (issue 4 reports
  /// mesh-independent measures).
  double B_max_iron_T = 0;
};

}  // namespace vca::solver
