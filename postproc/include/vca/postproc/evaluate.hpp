#pragma once
// Every post-processed quantity of one solved configuration (a sweep row without the
// derivatives over the sweep: F_virtual, k_B). Used by run_sweep() for each position and by
// tests and studies on single solves (conforming meshes).
#include <cstddef>
#include <string>
#include <vector>

#include <vca/postproc/postproc_options.hpp>
#include <vca/postproc/saturation.hpp>
#include <vca/postproc/sweep.hpp>
#include <vca/solver/magnetostatic_solver.hpp>

namespace vca::postproc {

/// Per-call timing split [s].
struct RowTimings {
  double stress = 0, inductance = 0, saturation = 0;
};

/// Lorentz and stress-tensor force, psi, L_inc and L_app (one more solve with the Newton factor
/// in hand, one frozen-permeability solve), energies and saturation of solution @p s of @p sv
/// (its last solve). @p A_zero: the solution on the same mesh with the driven coil's current
/// zero (the stress tensor subtracts its value, (T3.2)). @p coil the driven coil, @p sign its
/// reference direction (+1 = +phi), @p free_air from free_air_elements(sv, coil).
/// Sets I, F_lorentz, F_stress(_raw), psi, L_inc, L_app, energies, Newton iterations, saturation
/// and K = F_lorentz / I (NaN at I = 0); leaves x, F_virtual, kB, kB_exact and psi_magnet.
SweepRow evaluate_row(solver::MagnetostaticSolver& sv, const solver::Solution& s, const Eigen::VectorXd& A_zero,
                      std::size_t coil, double sign, const SaturationAnalyzer& sat, const std::vector<char>& free_air,
                      const PostprocOptions& po, RowTimings* timings = nullptr);

/// SweepRow::status of a solve: 0 converged, 1 Newton did not converge, 2 the solver broke down
/// (Solution::breakdown).
inline int solve_status(const solver::Solution& s) { return s.converged ? 0 : (s.breakdown ? 2 : 1); }

/// The row of a position that could not be solved: x, I, status and reason set, every computed
/// value NaN (run_sweep and solve_at).
SweepRow failed_row(double x, double I, int status, const std::string& reason);
/// A SweepResult with the case's names and the sweep's settings filled in (both kinds of sweep).
SweepResult sweep_result_of(const mesh::Model& model, const SweepOptions& options);

}  // namespace vca::postproc
