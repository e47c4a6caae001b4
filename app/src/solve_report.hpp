#pragma once
// Outputs of one magnetostatic solve (issue 3): solution.vtu and solve.json. Used by `vca solve`
// and available to `vca run` (write_solve_outputs with a sub-directory prefix).
#include <string>

#include <nlohmann/json.hpp>

#include <vca/common/output_dir.hpp>
#include <vca/casefile/case.hpp>
#include <vca/mesh/mesher.hpp>
#include <vca/solver/magnetostatic_solver.hpp>

namespace vca::app {

/// One solve of a case at coil position x, with its mesh and timings.
struct SolveRun {
  mesh::Problem problem;
  mesh::TriMesh mesh;
  mesh::MeshStats mesh_stats;
  solver::SolverOptions options;
  std::unique_ptr<solver::MagnetostaticSolver> solver;  ///< kept: factor in hand for post-processing
  solver::Solution solution;
  double x = 0;              ///< [m]
  double solve_seconds = 0;  ///< constructor + solve
};

/// Mesh and solve case @p c at position @p x [m] with the case's [solver] options.
SolveRun run_solve(const casefile::Case& c, double x);

/// solve.json (dofs, element_order, newton_iterations, final_residual, energy_J, coenergy_J,
/// B_max_iron_T, plus history, timings, per-coil psi and Lorentz force).
nlohmann::ordered_json solve_report(const casefile::Case& c, const SolveRun& run);

/// Write `<prefix>solution.vtu` and `<prefix>solve.json` into @p out (prefix e.g. "solve/").
void write_solve_outputs(OutputDir& out, const std::string& prefix, const casefile::Case& c, const SolveRun& run);

}  // namespace vca::app
