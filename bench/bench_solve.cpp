// Benchmark of issue 3: one nonlinear solve of cases/paper_cvca.toml at the default mesh (P2),
// everything from the mesh to the converged solution: setup (element geometry, material laws,
// dof map, sparsity pattern, CHOLMOD symbolic analysis), assembly (Jacobians and residuals),
// numeric factorisations, triangular solves, energies. Repeated; min and median wall times.
// Memory: peak resident set of the process (VmHWM).
//   ./build/bench/bench_solve [repeats] [x_mm] [auto|simplicial|supernodal] [mesh_scale]
// (mesh_scale multiplies every mesh size of the case: 0.5 = twice finer; for the factorisation
// comparison in docs/performance.md)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include <vca/common/units.hpp>
#include <vca/casefile/case.hpp>
#include <vca/mesh/mesher.hpp>
#include <vca/postproc/solve_at.hpp>
#include <vca/solver/blas_info.hpp>
#include <vca/solver/magnetostatic_solver.hpp>

#include "bench_args.hpp"

using namespace vca;

namespace {
double peak_rss_mb() {
  std::ifstream in("/proc/self/status");
  std::string key;
  while (in >> key) {
    if (key == "VmHWM:") {
      double kb = 0;
      in >> kb;
      return kb / 1024;
    }
    std::getline(in, key);
  }
  return 0;
}
double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}
double minimum(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }
}  // namespace

int main(int argc, char** argv) {
  const bench::Args args(argc, argv, "bench_solve [repeats] [x_mm] [auto|simplicial|supernodal] [mesh_scale]");
  args.at_most(4);
  const int repeats = args.has(1) ? static_cast<int>(args.integer(1, 1)) : 10;
  const double x = (args.has(2) ? args.number(2) : 0.0) * common::units::mm;
  std::string factorization = args.has(3) ? args.str(3) : "auto";
  if (factorization != "auto" && factorization != "simplicial" && factorization != "supernodal")
    args.fail("factorisation '{}' is not auto, simplicial or supernodal", factorization);
  const double scale = args.has(4) ? args.number(4) : 1.0;
  if (!(scale > 0)) args.fail("mesh_scale must be positive");
  const auto c = casefile::load_case(std::string(VCA_SOURCE_DIR) + "/cases/paper_cvca.toml");
  auto opts = c.solver;
  opts.factorization = factorization == "simplicial"   ? solver::FactorMethod::Simplicial
                       : factorization == "supernodal" ? solver::FactorMethod::Supernodal
                                                       : solver::FactorMethod::Auto;
  mesh::Problem pb = c.model.problem_at(x);
  pb.mesh.size *= scale;
  pb.mesh.max_size *= scale;
  for (auto& [k, v] : pb.mesh.region_size) v *= scale;
  solver::apply_order(opts, pb);
  mesh::MeshStats ms;
  const mesh::TriMesh m = mesh::generate_mesh(pb, &ms);
  std::vector<double> total, setup, assembly, factor, solve, post;
  solver::Solution sol;
  std::string linsolver;
  int factorizations = 0, residuals = 0;
  for (int rep = 0; rep < repeats; ++rep) {
    const auto t0 = std::chrono::steady_clock::now();
    solver::MagnetostaticSolver sv(pb, m, opts);
    sol = sv.solve();
    total.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    const auto& t = sv.timings();
    setup.push_back(t.setup);
    assembly.push_back(t.assembly);
    factor.push_back(t.factorization);
    solve.push_back(t.solve);
    post.push_back(t.post);
    factorizations = t.factorizations;
    residuals = t.residual_evaluations;
    linsolver = sv.linear_solver_description();
  }
  const auto& coil = pb.coils[0];
  std::printf("paper case, x = %.2f mm, P%d: %zu triangles, %zu nodes, %zu unknowns (mesh %.3f s)\n", x / common::units::mm,
              m.order, m.num_triangles(), m.nodes.size(), sol.dofs, ms.seconds);
  std::printf("linear solver: %s; BLAS: %s\n", linsolver.c_str(), solver::blas_description().c_str());
  std::printf("Newton: %d iterations, %d factorisations, %d residual evaluations, final residual %.2e\n",
              sol.newton_iterations, factorizations, residuals, sol.final_residual);
  std::printf("W = %.6f J, W' = %.6f J, B_max_iron = %.4f T, coil current %.4f A\n", sol.energy_J, sol.coenergy_J,
              sol.B_max_iron_T, coil.current);
  std::printf("wall time over %d runs [ms]     min    median\n", repeats);
  auto row = [](const char* name, const std::vector<double>& v) {
    std::printf("  %-28s %7.1f %7.1f\n", name, 1e3 * minimum(v), 1e3 * median(v));
  };
  row("setup (geometry, pattern, AMD)", setup);
  row("assembly", assembly);
  row("factorisation", factor);
  row("triangular solves", solve);
  row("energies, mu_r", post);
  row("total (setup + solve)", total);
  // Re-solves on a fixed band mesh (what a sweep does, issue 4): the coil window moves by 0.5 mm,
  // set_sources() keeps geometry, pattern and symbolic analysis; warm start from the last A.
  {
    const postproc::PositionSetup band_setup = postproc::position_setup(c.model, c.post);  // as the sweep
    mesh::Problem band = band_setup.problem(0.0);
    band.mesh = pb.mesh;
    const mesh::TriMesh mb = mesh::generate_mesh(band);
    solver::MagnetostaticSolver sv(band, mb, opts);
    solver::Solution prev = sv.solve();
    const int n = 20;
    int iterations = 0;
    double t_total = 0, t_factor = 0;
    for (int k = 1; k <= n; ++k) {
      const auto t0 = std::chrono::steady_clock::now();
      sv.set_sources(band_setup.problem(0.5e-3 * k));
      prev = sv.solve(&prev);
      t_total += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      t_factor += sv.timings().factorization;
      iterations += prev.newton_iterations;
    }
    std::printf("band mesh (sweep): %zu unknowns; %d warm-started re-solves at 0.5 mm steps: %.2f Newton "
                "iterations and %.1f ms each (%.1f ms factorisation)\n",
                prev.dofs, n, static_cast<double>(iterations) / n, 1e3 * t_total / n, 1e3 * t_factor / n);
  }
  // What `vca solve` does (postproc::solve_at): the sweep's band mesh, the zero-current field,
  // the solve at x warm-started from it, then evaluate_row (stress tensor, L_inc, L_app, saturation).
  {
    mesh::Model model = c.model;
    model.base.mesh = pb.mesh;
    postproc::SolveAtOptions o;
    o.solver = opts;
    o.post = c.post;
    o.mesh_x = 0.0;
    const auto t0 = std::chrono::steady_clock::now();
    const postproc::SolveAt r = postproc::solve_at(model, x, o);
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("solve_at (vca solve, band mesh): %zu unknowns, %.1f ms in all (mesh %.1f, zero-current solve %.1f); "
                "F = %.6f N, psi = %.6f Wb, L_inc = %.4f mH, %s\n",
                r.solution.dofs, 1e3 * t, 1e3 * r.zero.t_mesh, 1e3 * r.zero.t_solve, r.row.F_lorentz, r.row.psi,
                r.row.L_inc / common::units::mH, r.row.sat.saturated ? "saturated (T3.16)" : "not saturated (T3.16)");
  }
  std::printf("peak resident memory: %.1f MB\n", peak_rss_mb());
  return 0;
}
