#include "solve_report.hpp"

#include <chrono>

#include <vca/common/units.hpp>
#include <vca/mesh/vtu.hpp>
#include <vca/solver/blas_info.hpp>
#include <vca/solver/field.hpp>

namespace vca::app {

SolveRun run_solve(const casefile::Case& c, double x) {
  SolveRun run;
  run.x = x;
  run.options = c.solver;
  run.problem = c.model.problem_at(x);
  solver::apply_order(run.options, run.problem);
  run.mesh = mesh::generate_mesh(run.problem, &run.mesh_stats);
  const auto t0 = std::chrono::steady_clock::now();
  run.solver = std::make_unique<solver::MagnetostaticSolver>(run.problem, run.mesh, run.options);
  run.solution = run.solver->solve();
  run.solve_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return run;
}

nlohmann::ordered_json solve_report(const casefile::Case& c, const SolveRun& run) {
  const solver::Solution& s = run.solution;
  nlohmann::ordered_json j;
  j["case"] = c.model.name;
  j["x_mm"] = run.x / units::mm;
  j["dofs"] = s.dofs;
  j["element_order"] = s.order;
  j["quadrature_degree"] = s.quadrature_degree;
  j["triangles"] = run.mesh.num_triangles();
  j["nodes"] = run.mesh.nodes.size();
  j["newton_iterations"] = s.newton_iterations;
  j["final_residual"] = s.final_residual;
  j["energy_J"] = s.energy_J;
  j["coenergy_J"] = s.coenergy_J;
  j["B_max_iron_T"] = s.B_max_iron_T;
  nlohmann::ordered_json coils = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < run.problem.coils.size(); ++k) {
    const mesh::Coil& coil = run.problem.coils[k];
    const auto& q = run.solver->coil_quadrature(k);
    nlohmann::ordered_json cj;
    cj["name"] = coil.name;
    cj["turns"] = coil.turns;
    cj["current_A"] = coil.current;
    cj["J_A_per_mm2"] = coil.current_density() / units::A_per_mm2;
    cj["psi_Wb"] = solver::coil_flux_linkage(run.mesh, q, coil, s.A);
    cj["F_lorentz_N"] = solver::coil_force_z(run.mesh, q, coil, s.A);
    coils.push_back(cj);
  }
  j["coils"] = coils;
  nlohmann::ordered_json hist = nlohmann::ordered_json::array();
  for (const auto& h : s.history)
    hist.push_back({{"iteration", h.iteration},
                    {"residual", h.residual},
                    {"residual_after", h.residual_after},
                    {"update", h.update},
                    {"step_length", h.step_length},
                    {"line_search_evals", h.line_search_evals}});
  j["newton_history"] = hist;
  const auto& o = run.options;
  j["solver"] = {{"residual_tol", o.newton.rtol_residual},
                 {"update_tol", o.newton.rtol_update},
                 {"max_newton_iterations", o.newton.max_iterations},
                 {"line_search", o.newton.line_search},
                 {"linear_solver", run.solver->linear_solver_description()},
                 {"blas", solver::blas_description()}};
  const auto& t = run.solver->timings();
  j["timings_s"] = {{"mesh", run.mesh_stats.seconds},
                    {"setup", t.setup},
                    {"assembly", t.assembly},
                    {"factorization", t.factorization},
                    {"solve", t.solve},
                    {"post", t.post},
                    {"total_solve", run.solve_seconds}};
  return j;
}

// solution.vtu: point field A; cell fields B (element average, (B_r, B_z, 0)), |B|, mu_r.
void write_solve_outputs(OutputDir& out, const std::string& prefix, const casefile::Case& c, const SolveRun& run) {
  const solver::Solution& s = run.solution;
  const mesh::TriMesh& m = run.mesh;
  mesh::VtuField A{"A_Wb_per_m", 1, std::vector<double>(s.A.data(), s.A.data() + s.A.size())};
  mesh::VtuField B{"B_T", 3, {}}, Babs{"B_abs_T", 1, {}}, mu{"mu_r", 1, s.mu_r_element};
  const auto Bavg = solver::element_average_B(m, s.A);
  for (const auto& b : Bavg) {
    B.values.insert(B.values.end(), {b[0], b[1], 0.0});
    Babs.values.push_back(b.norm());
  }
  out.write(prefix + "solution.vtu", [&](std::ostream& os) { mesh::write_vtu(os, m, {A}, {B, Babs, mu}); });
  out.write_text(prefix + "solve.json", solve_report(c, run).dump(2) + "\n");
}

}  // namespace vca::app
