// Mesh refinement study of the post-processed quantities (docs/validation.md, "Post-processing"):
// the paper case (or VCA_CASE) with every mesh size scaled by SCALE, at the given positions.
//   band:       run_sweep() on the fixed band mesh (the coil a window), positions as given
//               (F_virtual from their co-energy differences: give a fine list for it)
//   conforming: one mesh per position, the coil a region of its own; postproc::solve_at on each
// Prints F three ways, psi, L_inc, L_app, the saturation verdict quantities and the pointwise max.
// Usage: ./build/bench/sweep_study band|conforming "x_mm,..." SCALE [stress_band_mm]
// (VCA_PRINT_REGIONS=1: band mode also prints every iron region's saturation fractions per row;
// VCA_CURRENT_SCALE=K: band mode at K times the case's current)
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include <vca/common/units.hpp>
#include <vca/casefile/case.hpp>
#include <vca/postproc/solve_at.hpp>
#include <vca/postproc/sweep.hpp>

#include "bench_args.hpp"

using namespace vca;

namespace {
void scale_mesh(mesh::MeshControls& mc, double s) {
  mc.size *= s;
  mc.max_size *= s;
  for (auto& [k, v] : mc.region_size) v *= s;
  for (auto& f : mc.refine) f.size *= s;
}
void print_row(double scale, std::size_t dofs, const postproc::SweepRow& r) {
  std::printf("%6.3f %6.2f %7zu %2d %.6e %.6e %.6e %.6e %.7e %.6e %.6e %.5f %.4f %.4f %.4f\n", scale, r.x / common::units::mm, dofs,
              r.newton_iterations, r.F_lorentz, r.F_stress_raw, r.F_stress, r.F_virtual, r.psi, r.L_inc / common::units::mH,
              r.L_app / common::units::mH, r.sat.sat_fraction, r.sat.B_avg_max_iron_T, r.sat.B_max_iron_T, r.sat.Bm_min_T);
  std::fflush(stdout);
}
}  // namespace

int main(int argc, char** argv) {
  const bench::Args args(argc, argv, "sweep_study band|conforming x_mm[,x_mm...] scale [stress_band_mm]   (case: $VCA_CASE or the paper case)");
  args.at_least(3);
  args.at_most(4);
  if (args.str(1) != "band" && args.str(1) != "conforming") args.fail("'{}' is not band or conforming", args.str(1));
  const bool band = args.str(1) == "band";
  std::vector<double> xs;
  {
    std::stringstream ss(args.str(2));
    std::string item;
    while (std::getline(ss, item, ',')) xs.push_back(args.number(item) * common::units::mm);
  }
  const double scale = args.number(3);
  if (!(scale > 0)) args.fail("scale must be positive");
  const char* case_env = std::getenv("VCA_CASE");
  casefile::Case c = casefile::load_case(case_env ? case_env : std::string(VCA_SOURCE_DIR) + "/cases/paper_cvca.toml");
  if (const char* cr = std::getenv("VCA_CORNER_REFINE"); cr && c.model.cvca) {
    // Experiment: refinement boxes (half-width 4 x size) at the CVCA's iron and magnet corners.
    const auto& p = *c.model.cvca;
    const double h = std::atof(cr) * common::units::mm, w = 4 * h;
    const double zm0 = p.x1 + p.x3, zm1 = zm0 + p.l_m;
    for (const auto& [r, z] : std::vector<std::pair<double, double>>{
             {p.r, p.x1}, {p.r + p.g, p.x1}, {p.r_m, zm0}, {p.r_m, zm1}, {p.r, p.L_A()}})
      c.model.base.mesh.refine.push_back({{std::max(0.0, r - w), r + w, z - w, z + w}, h});
  }
  scale_mesh(c.model.base.mesh, scale);
  postproc::PostprocOptions po = c.post;
  if (args.has(4)) po.stress_band = args.number(4) * common::units::mm;
  std::printf("# %s, scale %.3f, stress band %.2f mm\n# scale x_mm dofs newton F_lorentz_N F_stress_raw_N F_stress_N F_virtual_N "
              "psi_Wb L_inc_mH L_app_mH sat_fraction B_avg_max_T B_max_T Bm_min_T\n",
              band ? "band" : "conforming", scale, po.stress_band / common::units::mm);
  if (band) {
    postproc::SweepOptions so = casefile::sweep_options(c);
    so.x = xs;
    so.post = po;
    so.progress = false;
    if (const char* k = std::getenv("VCA_CURRENT_SCALE"))
      so.currents = {std::atof(k) * postproc::position_setup(c.model, po).own_current()};
    const postproc::SweepResult r = postproc::run_sweep(c.model, so);
    for (const auto& row : r.rows) print_row(scale, r.dofs, row);
    if (std::getenv("VCA_PRINT_REGIONS")) {
      // Per iron region: the volume fraction of disc-averaged |B| above the knee (T3.16) and the
      // pointwise and disc-averaged maxima, per position.
      std::printf("# x_mm I_A region fraction_avg_above_knee fraction_above_knee B_avg_max_T B_max_T_pointwise\n");
      for (const auto& row : r.rows)
        for (const auto& ir : row.sat.iron)
          std::printf("%6.2f %.4f %-14s %.5f %.5f %.4f %.4f\n", row.x / common::units::mm, row.I, ir.region.c_str(),
                      ir.fraction_avg_above_knee, ir.fraction_above_knee, ir.B_avg_max_T, ir.B_max_T);
    }
    std::printf("# wall %.2f s\n", r.timings.wall);
    return 0;
  }
  // postproc::solve_at with the coil a region of its own (a mesh per position).
  postproc::SolveAtOptions o;
  o.solver = c.solver;
  o.post = po;
  o.conforming = true;
  for (double x : xs) {
    postproc::SolveAt r = postproc::solve_at(c.model, x, o);
    r.row.F_virtual = 0;
    print_row(scale, r.solution.dofs, r.row);
  }
  return 0;
}
