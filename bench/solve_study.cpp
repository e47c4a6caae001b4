// Mesh refinement study of the paper case for the solver (docs/validation.md, "Solver"):
// solves cases/paper_cvca.toml at coil position x with every mesh size scaled by a factor and
// prints DOFs, Newton iterations, F_z (Lorentz) and the coil flux linkage psi.
//   ./build/bench/solve_study [x_mm] [order] [scale ...]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include <vca/common/units.hpp>
#include <vca/mesh/case_file.hpp>
#include <vca/mesh/mesher.hpp>
#include <vca/solver/magnetostatic_solver.hpp>

using namespace vca;

int main(int argc, char** argv) {
  const double x = (argc > 1 ? std::atof(argv[1]) : 0.0) * units::mm;
  const int order = argc > 2 ? std::atoi(argv[2]) : 2;
  std::vector<double> scales;
  for (int i = 3; i < argc; ++i) scales.push_back(std::atof(argv[i]));
  if (scales.empty()) scales = {2, 1.4142, 1, 0.7071, 0.5, 0.3536, 0.25};
  const auto c = mesh::load_case(std::getenv("VCA_CASE") ? std::getenv("VCA_CASE") : std::string(VCA_SOURCE_DIR) + "/cases/paper_cvca.toml");
  const auto opts = solver::parse_solver_options(c);
  std::printf("# x = %.3f mm, P%d\n# scale triangles dofs newton F_z_N psi_Wb W_J Wc_J Bmax_T t_mesh_s t_solve_s\n",
              x / units::mm, order);
  for (double s : scales) {
    mesh::Problem pb = c.problem_at(x);
    pb.mesh.order = order;
    pb.mesh.size *= s;
    pb.mesh.max_size *= s;
    for (auto& [k, v] : pb.mesh.region_size) v *= s;
    for (auto& f : pb.mesh.refine) f.size *= s;
    pb.mesh.max_segment_deg = std::min(5.0, 5.0 * s);
    mesh::MeshStats st;
    const mesh::TriMesh m = mesh::generate_mesh(pb, &st);
    const auto t0 = std::chrono::steady_clock::now();
    solver::MagnetostaticSolver sv(pb, m, opts);
    const solver::Solution sol = sv.solve();
    const double ts = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const auto& coil = sv.problem().coils[0];
    const double F = solver::coil_force_z(m, sv.coil_quadrature(0), coil, sol.A);
    const double psi = solver::coil_flux_linkage(m, sv.coil_quadrature(0), coil, sol.A);
    std::printf("%6.4f %8zu %8zu %3d %.8e %.8e %.8e %.8e %.4f %.3f %.3f\n", s, m.num_triangles(), sol.dofs,
                sol.newton_iterations, F, psi, sol.energy_J, sol.coenergy_J, sol.B_max_iron_T, st.seconds, ts);
    const auto& tm = sv.timings();
    std::printf("#   setup %.3f assembly %.3f factor %.3f (%d) solve %.3f post %.3f res_evals %d  %s\n", tm.setup,
                tm.assembly, tm.factorization, tm.factorizations, tm.solve, tm.post, tm.residual_evaluations,
                sv.linear_solver_description().c_str());
    for (const auto& h : sol.history)
      std::printf("#   it %d res %.3e -> %.3e upd %.3e alpha %.3f ls %d\n", h.iteration, h.residual, h.residual_after,
                  h.update, h.step_length, h.line_search_evals);
    std::fflush(stdout);
  }
  return 0;
}
