#include "solve_report.hpp"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include <vca/common/units.hpp>
#include <vca/mesh/vtu.hpp>
#include <vca/solver/blas_info.hpp>
#include <vca/solver/coil_quadrature.hpp>
#include <vca/postproc/body_force.hpp>
#include <vca/postproc/nodal_field.hpp>
#include <vca/postproc/probe.hpp>
#include <vca/solver/field.hpp>

namespace vca::app {

namespace {
/// A number, or null when it is not finite (JSON has no NaN).
nlohmann::ordered_json num(double v) { return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(); }
constexpr const char* kPointwiseNote =
    "pointwise maximum of |B| over the quadrature points of the iron: at re-entrant iron corners the field is "
    "singular and this grows under refinement; reported as such, it never decides the verdict (T3.12, T3.16)";
}  // namespace

SolveRun run_solve(const casefile::Case& c, double x) {
  postproc::SolveAtOptions o;
  o.solver = c.solver;
  o.post = c.post;
  // The sweep meshes the problem at its first position: the same mesh here (issue 11.3).
  if (!c.sweep.x.empty()) o.mesh_x = c.sweep.x.front();
  SolveRun run;
  run.at = postproc::solve_at(c.model, x, o);
  run.x = x;
  run.options = c.solver;
  run.problem = run.at.problem;
  run.mesh = run.at.mesh();
  run.mesh_stats = run.at.zero.mesh_stats;
  run.solver = &run.at.solver();
  run.solution = run.at.solution;
  run.solve_seconds = run.at.solve_seconds;
  return run;
}

nlohmann::ordered_json saturation_verdict_json(const postproc::SaturationReport& s) {
  nlohmann::ordered_json v;
  const bool iron = !s.iron.empty();
  v["saturated"] = s.saturated;
  v["threshold"] = s.sat_threshold;
  v["worst_region"] = iron ? nlohmann::ordered_json(s.sat_region) : nlohmann::ordered_json();
  v["worst_fraction"] = iron ? num(s.sat_region_fraction) : nlohmann::ordered_json();
  v["definition"] = "an iron region is saturated when more than `threshold` of its volume has a disc-averaged "
                    "|B| above its material's knee (docs/theory.md T3.16); the pointwise maximum never decides";
  return v;
}

std::string saturation_verdict_text(const postproc::SaturationReport& s) {
  if (s.iron.empty()) return "no iron";
  const double pct = 100 * s.sat_region_fraction;
  if (s.saturated) return fmt::format("SATURATED: {} {:.0f} % of its volume above the knee", s.sat_region, pct);
  return fmt::format("not saturated ({} {:.0f} % of its volume above the knee, threshold {:.0f} %)", s.sat_region, pct,
                     100 * s.sat_threshold);
}

nlohmann::ordered_json solve_report(const casefile::Case& c, const SolveRun& run) {
  const solver::Solution& s = run.solution;
  const postproc::SolveAt& at = run.at;
  const postproc::SweepRow& row = at.row;
  nlohmann::ordered_json j;
  j["case"] = c.model.name;
  j["x_mm"] = run.x / common::units::mm;
  j["dofs"] = s.dofs;
  j["element_order"] = s.order;
  j["quadrature_degree"] = s.quadrature_degree;
  j["triangles"] = run.mesh.num_triangles();
  j["nodes"] = run.mesh.nodes.size();
  // How the problem was posed and meshed (the sweep's way, issue 11.3).
  j["coil_model"] = at.setup.coil_model == mesh::CoilModel::Band ? "band" : "conforming";
  j["mesh_x_mm"] = at.mesh_x / common::units::mm;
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
    cj["J_A_per_mm2"] = coil.current_density() / common::units::A_per_mm2;
    cj["psi_Wb"] = solver::coil_flux_linkage(run.mesh, q, coil, s.A);
    cj["F_lorentz_N"] = solver::coil_force_z(run.mesh, q, coil, s.A);
    if (coil.window)
      cj["window_mm"] = {coil.window->r0 / common::units::mm, coil.window->r1 / common::units::mm, coil.window->z0 / common::units::mm,
                         coil.window->z1 / common::units::mm};
    if (coil.region >= 0) cj["region"] = run.problem.regions[static_cast<std::size_t>(coil.region)].name;
    coils.push_back(cj);
  }
  j["coils"] = coils;
  // The driven coil evaluated as a sweep row (postproc::evaluate_row; table.csv's columns).
  if (at.setup.has_coil) {
    nlohmann::ordered_json d;
    d["name"] = run.problem.coils[at.setup.coil].name;
    d["reference_direction"] = at.setup.sign > 0 ? "+phi" : "-phi";
    d["I_A"] = num(row.I);
    d["F_lorentz_N"] = num(row.F_lorentz);
    d["F_stress_N"] = num(row.F_stress);
    d["F_virtual_N"] = nullptr;
    d["F_virtual_note"] = "dW'/dx needs neighbouring positions: given by the sweep (table.csv), not by one solve";
    d["K_N_per_A"] = num(row.K);
    d["psi_Wb"] = num(row.psi);
    d["psi_magnet_Wb"] = num(row.psi_magnet);
    d["kB_exact_Vs_per_m"] = num(row.kB_exact);
    d["L_inc_mH"] = num(row.L_inc / common::units::mH);
    d["L_app_mH"] = num(row.L_app / common::units::mH);
    j["driven_coil"] = d;
  }
  // (T3.16) The one saturation verdict, as sweep.json's saturation.verdict at this position.
  {
    const postproc::SaturationReport& sr = row.sat;
    nlohmann::ordered_json sj = saturation_verdict_json(sr);
    sj.erase("definition");
    sj["verdict"] = saturation_verdict_json(sr);
    nlohmann::ordered_json regions = nlohmann::ordered_json::array();
    for (const auto& ir : sr.iron)
      regions.push_back({{"region", ir.region},
                         {"material", ir.material},
                         {"B_knee_T", ir.B_knee_T},
                         {"fraction_avg_above_knee", ir.fraction_avg_above_knee},
                         {"saturated", ir.saturated},
                         {"fraction_above_knee", ir.fraction_above_knee},
                         {"B_avg_max_T", ir.B_avg_max_T},
                         {"B_max_T_pointwise", ir.B_max_T}});
    sj["regions"] = regions;
    sj["sat_fraction"] = num(sr.sat_fraction);
    sj["B_avg_max_iron_T"] = num(sr.B_avg_max_iron_T);
    sj["B_max_iron_T_pointwise"] = num(sr.B_max_iron_T);
    sj["B_max_iron_T_note"] = kPointwiseNote;
    sj["demag_ok"] = sr.demag_ok;
    j["saturation"] = sj;
  }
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
                    {"zero_current_solve", at.zero.t_solve},
                    {"total_solve", run.solve_seconds}};
  return j;
}

nlohmann::ordered_json body_forces_json(const casefile::Case& c, const SolveRun& run) {
  postproc::BodyForceOptions o;
  o.band = c.post.stress_band;
  o.solver = c.solver;
  nlohmann::ordered_json arr = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < c.bodies.size(); ++k) {
    const postproc::BodySpec& b = c.bodies[k];
    // The zero-current field of the solve (driven coil off) for the subtraction (T3.19).
    postproc::ZeroCurrentReference zero;
    if (run.at.setup.has_coil && run.at.zero.solution.A.size() == run.solution.A.size())
      zero = {&run.at.zero.solution, run.at.setup.coil};
    const postproc::BodyForce f = postproc::body_force(*run.solver, run.solution, b, o, zero);
    nlohmann::ordered_json j;
    j["name"] = b.name;
    j["regions"] = b.parts;
    j["F_stress_N"] = num(f.F_stress);
    j["F_virtual_N"] = num(f.F_virtual);
    j["F_stress_raw_N"] = num(f.F_stress_raw);
    j["zero_current_subtracted"] = f.subtracted;
    j["delta_mm"] = f.delta / common::units::mm;
    j["elements"] = f.elements;
    j["band_elements"] = f.band_elements;
    j["valid"] = f.valid;
    if (!f.reason.empty()) j["reason"] = f.reason;
    arr.push_back(j);
  }
  return arr;
}

nlohmann::ordered_json write_probes(common::OutputDir& out, const std::string& prefix, const postproc::ProbeSet& set,
                                   const SolveRun& run, const std::string& title) {
  const postproc::Prober prober(run.mesh, run.solver->laws());
  const postproc::ProbeResults res = postproc::evaluate_probes(prober, run.solution.A, set);
  const std::vector<std::string> files = postproc::write_probe_outputs(out, prefix, set, res, title);
  std::size_t n = res.points.size(), ok = 0;
  for (const auto& s : res.points) ok += s.status == "ok";
  for (const auto& l : res.lines) {
    n += l.size();
    for (const auto& s : l) ok += s.status == "ok";
  }
  nlohmann::ordered_json j;
  j["points"] = set.points.size();
  j["lines"] = set.lines.size();
  j["samples"] = n;
  j["samples_outside"] = n - ok;
  nlohmann::ordered_json pts = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < set.points.size(); ++k) {
    const auto& s = res.points[k];
    pts.push_back({{"name", set.points[k].name},
                   {"r_mm", s.x[0] / common::units::mm},
                   {"z_mm", s.x[1] / common::units::mm},
                   {"region", s.region},
                   {"status", s.status},
                   {"B_r_T", num(s.B[0])},
                   {"B_z_T", num(s.B[1])},
                   {"B_T", num(s.B.norm())}});
  }
  j["values"] = pts;
  std::vector<std::string> names;
  for (const auto& f : files) names.push_back(f.substr(prefix.size()));
  j["files"] = names;
  j["definition"] = "B, H and A_phi from the element containing each point (not a cell average); beyond the open "
                    "boundary's inner radius the physical field mapped back from the shell (docs/theory.md T3.18)";
  return j;
}

// solution.vtu: point fields A and the recovered nodal B (T3.14: B_nodal_T = (B_r, B_z, 0),
// B_nodal_abs_T; smooth, what ParaView interpolates); cell fields B (element average,
// (B_r, B_z, 0)), |B|, mu_r, and
// coil_fraction: the fraction of each cell's area inside the coil's cross-section (1 in a
// conforming coil region; in a band mesh the coil is a window in the band region "coil_band",
// whose cells the region tag marks as a whole: coil_fraction shows where the coil sits at x).
void write_solve_outputs(common::OutputDir& out, const std::string& prefix, const casefile::Case& c, const SolveRun& run) {
  const solver::Solution& s = run.solution;
  const mesh::TriMesh& m = run.mesh;
  mesh::VtuField A{"A_Wb_per_m", 1, std::vector<double>(s.A.data(), s.A.data() + s.A.size())};
  mesh::VtuField Bn{"B_nodal_T", 3, {}}, Bn_abs{"B_nodal_abs_T", 1, {}};
  {
    const postproc::NodalB nb = postproc::recover_nodal_B(m, s.A);
    for (std::size_t i = 0; i < nb.B.size(); ++i) Bn.values.insert(Bn.values.end(), {nb.B[i][0], nb.B[i][1], 0.0});
    Bn_abs.values = nb.B_abs;
  }
  mesh::VtuField B{"B_T", 3, {}}, Babs{"B_abs_T", 1, {}}, mu{"mu_r", 1, s.mu_r_element};
  const auto Bavg = solver::element_average_B(m, s.A);
  for (const auto& b : Bavg) {
    B.values.insert(B.values.end(), {b[0], b[1], 0.0});
    Babs.values.push_back(b.norm());
  }
  mesh::VtuField coil{"coil_fraction", 1, std::vector<double>(m.num_triangles(), 0.0)};
  for (const mesh::Coil& cl : run.problem.coils)
    for (std::size_t t = 0; t < m.num_triangles(); ++t) {
      if (cl.window) {
        const auto& tri = m.tri[t];
        const mesh::Point a = m.nodes[static_cast<std::size_t>(tri[0])], b = m.nodes[static_cast<std::size_t>(tri[1])],
                          d = m.nodes[static_cast<std::size_t>(tri[2])];
        const std::vector<mesh::Point> poly = solver::clip_triangle(a, b, d, *cl.window);
        double area = 0;
        for (std::size_t i = 0; i < poly.size(); ++i) {
          const mesh::Point& p = poly[i];
          const mesh::Point& q = poly[(i + 1) % poly.size()];
          area += 0.5 * (p.x() * q.y() - q.x() * p.y());
        }
        const double full = 0.5 * std::abs((b - a).x() * (d - a).y() - (b - a).y() * (d - a).x());
        if (full > 0) coil.values[t] += std::abs(area) / full;
      } else if (cl.region >= 0 && m.tri_region[t] == cl.region) {
        coil.values[t] += 1.0;
      }
    }
  out.write(prefix + "solution.vtu", [&](std::ostream& os) { mesh::write_vtu(os, m, {A, Bn, Bn_abs}, {B, Babs, mu, coil}); });
  nlohmann::ordered_json report = solve_report(c, run);
  if (!c.bodies.empty()) report["bodies"] = body_forces_json(c, run);
  if (!c.probes.empty()) report["probes"] = write_probes(out, prefix, c.probes, run, c.name());
  out.write_text(prefix + "solve.json", report.dump(2) + "\n");
}

}  // namespace vca::app
