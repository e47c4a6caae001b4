#pragma once
// Outputs of one magnetostatic solve (issue 3): solution.vtu and solve.json. Used by `vca solve`,
// `vca render` and `vca run` (write_solve_outputs with a sub-directory prefix). The solve itself
// is postproc::solve_at() (issue 11.3): the problem, mesh and sequence of the sweep, so that
// solve.json and the sweep's table.csv give the same numbers at the same x.
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include <vca/common/output_dir.hpp>
#include <vca/casefile/case.hpp>
#include <vca/mesh/mesher.hpp>
#include <vca/postproc/probe.hpp>
#include <vca/postproc/solve_at.hpp>
#include <vca/solver/magnetostatic_solver.hpp>

namespace vca::app {

/// One solve of a case at coil position x, with its mesh and timings.
struct SolveRun {
  postproc::SolveAt at;      ///< the solve: mesh, zero-current field, solver, evaluation (at.row)
  mesh::Problem problem;     ///< at x with the case's currents (= at.problem)
  mesh::TriMesh mesh;        ///< the mesh solved on (a copy of at.mesh(): the sweep's band mesh for [cvca])
  mesh::MeshStats mesh_stats;
  solver::SolverOptions options;
  const solver::MagnetostaticSolver* solver = nullptr;  ///< = &at.solver() (owned by at): factor in hand
  solver::Solution solution;  ///< the field at x (= at.solution)
  double x = 0;              ///< [m]
  double solve_seconds = 0;  ///< both solves and the evaluation
};

/// Solve case @p c at position @p x [m] with the case's [solver] and [postproc] options, on the
/// sweep's mesh (meshed at the case's first sweep position): postproc::solve_at(). Throws on a
/// failed solve (exit 3).
SolveRun run_solve(const casefile::Case& c, double x);

/// The saturation verdict of one solution (T3.16), the block `verdict` of solve.json and
/// render.json (the keys of sweep.json's saturation.verdict that one position has).
nlohmann::ordered_json saturation_verdict_json(const postproc::SaturationReport& s);
/// "SATURATED: bottom_plate 23 % of its volume above the knee" / "not saturated (...)".
std::string saturation_verdict_text(const postproc::SaturationReport& s);

/// solve.json (dofs, element_order, newton_iterations, final_residual, energy_J, coenergy_J,
/// B_max_iron_T, plus history, timings, per-coil psi and Lorentz force, the driven coil's
/// evaluation and the saturation verdict).
nlohmann::ordered_json solve_report(const casefile::Case& c, const SolveRun& run);

/// The force on each [[body]] of @p c (postproc::body_force: weighted stress tensor and virtual
/// work): solve.json's `bodies`.
nlohmann::ordered_json body_forces_json(const casefile::Case& c, const SolveRun& run);

/// Evaluate @p set on the solution of @p run and write `<prefix>probes.csv` and
/// `<prefix>line_<name>.csv/.png` (postproc::write_probe_outputs); returns the JSON summary
/// (solve.json's and probe.json's `probes`).
nlohmann::ordered_json write_probes(common::OutputDir& out, const std::string& prefix, const postproc::ProbeSet& set,
                                   const SolveRun& run, const std::string& title);

/// Write `<prefix>solution.vtu` and `<prefix>solve.json` into @p out (prefix e.g. "solve/"), and
/// the case's probes (write_probes; solve.json then has `probes`).
void write_solve_outputs(common::OutputDir& out, const std::string& prefix, const casefile::Case& c, const SolveRun& run);

}  // namespace vca::app
