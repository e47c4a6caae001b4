// Mesh refinement study of the paper case for the solver (docs/validation.md, "Solver").
// Solves cases/paper_cvca.toml with every mesh size of the case scaled by a factor and prints
// DOFs, Newton iterations, the Lorentz force F_z on the coil, its flux linkage psi, W, W' and
// B_max in the iron.
//   conforming: the coil is a region of its own at each position x (a mesh per position);
//   band:       the coil's travel band is meshed once (at x = 0) and the coil is a window moved
//               to each x on that fixed mesh (what a sweep does).
// Usage: ./build/bench/solve_study conforming|band order "x_mm,..." scale...
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include <vca/common/units.hpp>
#include <vca/casefile/case.hpp>
#include <vca/mesh/mesher.hpp>
#include <vca/solver/magnetostatic_solver.hpp>

#include "bench_args.hpp"

using namespace vca;

namespace {
void scale_mesh(mesh::Problem& pb, double s) {
  pb.mesh.size *= s;
  pb.mesh.max_size *= s;
  for (auto& [k, v] : pb.mesh.region_size) v *= s;
  for (auto& f : pb.mesh.refine) f.size *= s;
}
}  // namespace

int main(int argc, char** argv) {
  const bench::Args args(argc, argv, "solve_study conforming|band order(1|2) x_mm[,x_mm...] scale...   (case: $VCA_CASE or the paper case)");
  args.at_least(4);
  if (args.str(1) != "band" && args.str(1) != "conforming") args.fail("'{}' is not conforming or band", args.str(1));
  const bool band = args.str(1) == "band";
  const int order = static_cast<int>(args.integer(2, 1));
  if (order > 2) args.fail("order must be 1 or 2");
  std::vector<double> xs;
  {
    std::stringstream ss(args.str(3));
    std::string item;
    while (std::getline(ss, item, ',')) xs.push_back(args.number(item) * units::mm);
  }
  std::vector<double> scales;
  for (int i = 4; i < argc; ++i) {
    scales.push_back(args.number(i));
    if (!(scales.back() > 0)) args.fail("a scale must be positive");
  }
  const char* case_env = std::getenv("VCA_CASE");
  const auto c = casefile::load_case(case_env ? case_env : std::string(VCA_SOURCE_DIR) + "/cases/paper_cvca.toml");
  const auto opts = c.solver;
  const auto model = band ? mesh::CoilModel::Band : mesh::CoilModel::Conforming;
  std::printf("# %s, P%d\n# scale x_mm triangles dofs newton F_z_N psi_Wb W_J Wc_J Bmax_T t_solve_s\n",
              band ? "band (one mesh, moving window)" : "conforming (one mesh per position)", order);
  for (double s : scales) {
    mesh::Problem pb0 = c.model.problem_at(band ? 0.0 : xs.front(), model);
    pb0.mesh.order = order;
    scale_mesh(pb0, s);
    mesh::TriMesh m_band;
    if (band) m_band = mesh::generate_mesh(pb0);
    solver::Solution prev;
    for (double x : xs) {
      mesh::Problem pb = c.model.problem_at(x, model);
      pb.mesh = pb0.mesh;
      const mesh::TriMesh m_conf = band ? mesh::TriMesh{} : mesh::generate_mesh(pb);
      const mesh::TriMesh& m = band ? m_band : m_conf;
      const auto t0 = std::chrono::steady_clock::now();
      solver::MagnetostaticSolver sv(pb, m, opts);
      const solver::Solution sol = sv.solve();
      const double ts = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const auto& coil = sv.problem().coils[0];
      const double F = solver::coil_force_z(m, sv.coil_quadrature(0), coil, sol.A);
      const double psi = solver::coil_flux_linkage(m, sv.coil_quadrature(0), coil, sol.A);
      std::printf("%6.4f %6.2f %8zu %8zu %3d %.8e %.8e %.8e %.8e %.4f %.3f\n", s, x / units::mm, m.num_triangles(),
                  sol.dofs, sol.newton_iterations, F, psi, sol.energy_J, sol.coenergy_J, sol.B_max_iron_T, ts);
      std::fflush(stdout);
    }
  }
  return 0;
}
