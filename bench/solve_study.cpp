// Mesh refinement study of the paper case for the solver (docs/validation.md, "Solver").
// Solves cases/paper_cvca.toml with every mesh size of the case scaled by a factor and prints
// DOFs, Newton iterations, the Lorentz force F_z on the coil, its flux linkage psi, W, W' and
// B_max in the iron. Each solve is postproc::solve_at (what `vca solve` does), so t_solve_s
// includes the zero-current solve and the evaluation (stress tensor, inductances, saturation).
//   conforming: the coil is a region of its own at each position x (a mesh per position);
//   band:       the coil's travel band is meshed once (at x = 0) and the coil is a window moved
//               to each x on that fixed mesh (what a sweep does).
// Usage: ./build/bench/solve_study conforming|band order "x_mm,..." scale...
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include <vca/common/units.hpp>
#include <vca/casefile/case.hpp>
#include <vca/postproc/solve_at.hpp>

#include "bench_args.hpp"

using namespace vca;

namespace {
void scale_mesh(mesh::MeshControls& mc, double s) {
  mc.size *= s;
  mc.max_size *= s;
  for (auto& [k, v] : mc.region_size) v *= s;
  for (auto& f : mc.refine) f.size *= s;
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
    while (std::getline(ss, item, ',')) xs.push_back(args.number(item) * common::units::mm);
  }
  std::vector<double> scales;
  for (int i = 4; i < argc; ++i) {
    scales.push_back(args.number(i));
    if (!(scales.back() > 0)) args.fail("a scale must be positive");
  }
  const char* case_env = std::getenv("VCA_CASE");
  const auto c = casefile::load_case(case_env ? case_env : std::string(VCA_SOURCE_DIR) + "/cases/paper_cvca.toml");
  auto opts = c.solver;
  opts.order = order;
  std::printf("# %s, P%d\n# scale x_mm triangles dofs newton F_z_N psi_Wb W_J Wc_J Bmax_T t_solve_s\n",
              band ? "band (one mesh, moving window)" : "conforming (one mesh per position)", order);
  // postproc::solve_at, as `vca solve`: band = the sweep's mesh (meshed at x = 0), the zero-current
  // field first; conforming = the coil a region of its own, a mesh per position.
  for (double s : scales) {
    mesh::Model model = c.model;
    scale_mesh(model.base.mesh, s);
    postproc::SolveAtOptions o;
    o.solver = opts;
    o.post = c.post;
    o.conforming = !band;
    if (band) o.mesh_x = 0.0;
    for (double x : xs) {
      const postproc::SolveAt r = postproc::solve_at(model, x, o);
      const solver::Solution& sol = r.solution;
      std::printf("%6.4f %6.2f %8zu %8zu %3d %.8e %.8e %.8e %.8e %.4f %.3f\n", s, x / common::units::mm, r.mesh().num_triangles(),
                  sol.dofs, sol.newton_iterations, r.row.F_lorentz, r.row.psi / r.setup.sign, sol.energy_J, sol.coenergy_J,
                  sol.B_max_iron_T, r.solve_seconds);
      std::fflush(stdout);
    }
  }
  return 0;
}
