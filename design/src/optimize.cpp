#include <vca/design/optimize.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <vca/common/csv.hpp>
#include <vca/common/error.hpp>
#include <vca/common/log.hpp>
#include <vca/common/units.hpp>
#include <vca/design/cvca_front.hpp>
#include <vca/design/hypervolume.hpp>
#include <vca/plot/chart.hpp>
#include <vca/raster/png.hpp>

#include "figure_png.hpp"

namespace vca::design {

namespace {

constexpr double mm = common::units::mm;
constexpr double mm3 = common::units::mm3;
constexpr double Apmm2 = common::units::A_per_mm2;

// Number of samples of the analytic front for its reference hypervolume: the sampled curve's HV
// approaches the exact one from below with an error O(1/n); 20000 leaves < 1e-4 (tested).
constexpr std::size_t analytic_samples = 20000;

}  // namespace

OptimizeResult run_optimize(const DesignSettings& s, const Nsga2Observer& observer) {
  OptimizeResult res;
  res.settings = s;
  const CvcaProblem problem(s.spec, s.bounds, s.limits, s.correction);
  const auto t0 = std::chrono::steady_clock::now();
  res.nsga = run_nsga2(problem, s.nsga, observer);

  const auto& nr = res.nsga;
  if (nr.front.empty())
    throw common::SolverError(fmt::format(
        "optimize: no feasible design after {} generations ({} evaluations); smallest constraint "
        "violation {:.3g}. Check the ranges, F_N, P_max_W and objective_max_mm in [design] of {}",
        nr.generations, nr.evaluations, *std::min_element(nr.violation.begin(), nr.violation.end()), s.file));

  // The front: NSGA-II's feasible non-dominated members, or their polished set (T5.39).
  std::vector<double> fx, ff;
  if (s.polish) {
    const auto tp = std::chrono::steady_clock::now();
    res.polish = polish_front(problem, nr, nr.front, s.polish_options);
    res.polish_wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - tp).count();
    fx = res.polish->x;
    ff = res.polish->f;
  } else {
    for (std::size_t i : nr.front) {
      fx.insert(fx.end(), nr.x.begin() + static_cast<std::ptrdiff_t>(i * 4), nr.x.begin() + static_cast<std::ptrdiff_t>(i * 4 + 4));
      ff.insert(ff.end(), nr.f.begin() + static_cast<std::ptrdiff_t>(i * 3), nr.f.begin() + static_cast<std::ptrdiff_t>(i * 3 + 3));
    }
  }
  res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  // Rows: sorted by g (then r, r_m), exact duplicates of the objective vector dropped.
  std::vector<std::size_t> idx(ff.size() / 3);
  for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
  auto obj = [&](std::size_t i, int k) { return ff[i * 3 + static_cast<std::size_t>(k)]; };
  std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) {
    for (int k : {1, 0, 2})
      if (obj(a, k) != obj(b, k)) return obj(a, k) < obj(b, k);
    return a < b;
  });
  idx.erase(std::unique(idx.begin(), idx.end(),
                        [&](std::size_t a, std::size_t b) {
                          return obj(a, 0) == obj(b, 0) && obj(a, 1) == obj(b, 1) && obj(a, 2) == obj(b, 2);
                        }),
            idx.end());
  std::vector<double> f;
  for (std::size_t i : idx) {
    const DesignVariables v = apply_family_rule(s, CvcaProblem::variables(&fx[i * 4]));
    ParetoRow row;
    row.design = evaluate_circuit(corrected_spec(s.spec, s.correction, v), v);
    row.stator = size_stator(s, geometry_of(row.design), stator_flux(s, row.design.r_m, s.spec.B_m), false);
    res.front.push_back(row);
    f.insert(f.end(), {row.design.r, row.design.g, row.design.r_m});
  }

  const std::vector<double> ref = s.nsga.hv_reference;
  res.hv_analytic = hypervolume(cvca_reference_front(s.spec, s.bounds, s.limits, analytic_samples), ref);
  res.hv_front = hypervolume(ff, ref);
  const double final_hv = nr.hv_history.back();
  for (std::size_t k = 0; k < nr.hv_history.size(); ++k)
    if (nr.hv_history[k] >= 0.999 * final_hv) {
      res.generations_to_999 = k;
      res.evaluations_to_999 = nr.evaluations_history[k];
      break;
    }

  res.selected = select_index(s, f);
  res.rounded = round_design(s, res.front[res.selected].design);
  // The [cvca] by the one candidate mapping (candidate_geometry.hpp): the case's magnetisation,
  // current direction, c_in and x; the stator by the flux rule, whole millimetres when rounding.
  CandidateTemplate tmpl = candidate_template(s);
  if (s.round_to_mm) tmpl.stator_grid = common::units::mm;
  const CandidateGeometry cg = candidate_geometry(s, tmpl, res.rounded.geo);
  res.cvca_stator = cg.stator;
  res.cvca = cg.cvca;
  res.cvca_warnings = cg.warnings;
  res.table3 = check_table3(s.spec, s.line, s.bounds);
  return res;
}

// ---- pareto.csv -------------------------------------------------------------------------------

std::string pareto_csv_text(const OptimizeResult& res) {
  common::CsvTable t;
  t.columns = {"B_g_T", "J_A_per_mm2", "l_m_mm", "l_mm", "r_mm", "g_mm", "r_m_mm", "F_N", "P_W",
               "i_w_A", "V_V", "R_ohm", "g6_P_minus_P_max_W", "g7_r_m_minus_r_mm", "g7_minus_r_m_mm",
               "g8_c_minus_g_mm", "violation", "Phi_Wb", "x1_mm", "x2_mm", "x3_mm", "R_A_mm", "L_A_mm",
               "selected"};
  for (std::size_t i = 0; i < res.front.size(); ++i) {
    const auto& d = res.front[i].design;
    const auto& st = res.front[i].stator;
    t.rows.push_back({d.var.B_g, d.var.J / Apmm2, d.var.l_m / mm, d.var.l / mm, d.r / mm, d.g / mm,
                      d.r_m / mm, d.F, d.P, d.i_w, d.V, d.R, d.c_g6_W, d.c_g7_mm, d.c_g7r_mm, d.c_g8_mm,
                      d.violation, d.Phi, st.x1 / mm, st.x2 / mm, st.x3 / mm, st.R_A / mm, st.L_A / mm,
                      i == res.selected ? 1.0 : 0.0});
  }
  std::ostringstream os;
  common::write_csv(os, t);
  return os.str();
}

// ---- optimize.json ----------------------------------------------------------------------------

namespace {

nlohmann::json design_json(const CircuitDesign& d, const StatorSizing& st) {
  return {{"B_g_T", d.var.B_g},       {"J_A_per_mm2", d.var.J / Apmm2}, {"l_m_mm", d.var.l_m / mm},
          {"l_mm", d.var.l / mm},     {"r_mm", d.r / mm},               {"g_mm", d.g / mm},
          {"r_m_mm", d.r_m / mm},     {"F_N", d.F},                     {"P_W", d.P},
          {"i_w_A", d.i_w},           {"V_V", d.V},                     {"R_ohm", d.R},
          {"Phi_Wb", d.Phi},          {"g6_P_minus_P_max_W", d.c_g6_W}, {"g7_r_m_minus_r_mm", d.c_g7_mm},
          {"g8_c_minus_g_mm", d.c_g8_mm}, {"violation", d.violation},
          {"x1_mm", st.x1 / mm},      {"x2_mm", st.x2 / mm},            {"x3_mm", st.x3 / mm}};
}

nlohmann::json forward_json(const ForwardResult& f) {
  return {{"B_g_T", f.B_g}, {"H_m_kA_per_m", f.H_m / common::units::kA_per_m}, {"B_m_T", f.B_m}, {"F_N", f.F},
          {"P_W", f.P},     {"i_w_A", f.i_w}, {"V_V", f.V}, {"R_ohm", f.R},
          {"permeance_coefficient", f.permeance_coefficient}};
}

nlohmann::json geometry_json(const CircuitGeometry& g) {
  return {{"r_mm", g.r / mm}, {"g_mm", g.g / mm}, {"r_m_mm", g.r_m / mm}, {"l_m_mm", g.l_m / mm},
          {"l_mm", g.l / mm}, {"J_A_per_mm2", g.J / Apmm2}};
}

nlohmann::json cvca_json(const mesh::CvcaParams& p) {
  return {{"r_mm", p.r / mm},       {"g_mm", p.g / mm},     {"r_m_mm", p.r_m / mm}, {"l_m_mm", p.l_m / mm},
          {"l_mm", p.l / mm},       {"c_mm", p.c / mm},     {"c_in_mm", p.c_in / mm}, {"s_mm", p.s / mm},
          {"N", p.N},               {"J_A_per_mm2", p.J / Apmm2}, {"x1_mm", p.x1 / mm},
          {"x2_mm", p.x2 / mm},     {"x3_mm", p.x3 / mm},   {"x_mm", p.x / mm},
          {"core_material", p.core_material}, {"magnet_material", p.magnet_material},
          {"coil_material", p.coil_material}, {"R_A_mm", p.R_A() / mm}, {"L_A_mm", p.L_A() / mm},
          {"magnetisation_deg", p.direction / common::units::deg}, {"current_direction", p.coil_sign < 0 ? "-phi" : "+phi"}};
}

const char* rule_name(SelectionRule r) {
  switch (r) {
    case SelectionRule::Knee: return "knee";
    case SelectionRule::Compromise: return "compromise";
    default: return "nearest";
  }
}
const char* family_name(FamilyRule r) {
  switch (r) {
    case FamilyRule::MinPower: return "min_power";
    case FamilyRule::MinMagnet: return "min_magnet";
    default: return "none";
  }
}

}  // namespace

std::string optimize_json_text(const OptimizeResult& res) {
  const auto& s = res.settings;
  const auto& nr = res.nsga;
  nlohmann::json j;
  j["generations"] = nr.generations;
  j["evaluations"] = nr.evaluations;
  // "hypervolume", its ratio and history: NSGA-II's own front; "front_*": the front written to
  // pareto.csv (polished when "polish" is present, T5.39).
  j["hypervolume"] = nr.hv_history.back() / mm3;
  j["front_hypervolume"] = res.hv_front / mm3;
  j["hypervolume_unit"] = "mm^3";
  std::vector<double> hist;
  for (double h : nr.hv_history) hist.push_back(h / mm3);
  j["hypervolume_history"] = hist;
  j["evaluations_history"] = nr.evaluations_history;
  j["seed"] = s.nsga.seed;
  j["wall_s"] = res.wall_s;
  j["converged"] = nr.converged;
  j["stop_reason"] = nr.stop_reason;
  j["population"] = s.nsga.population;
  j["front_size"] = res.front.size();
  j["hv_reference_mm"] = {s.nsga.hv_reference[0] / mm, s.nsga.hv_reference[1] / mm, s.nsga.hv_reference[2] / mm};
  j["hypervolume_analytic_front"] = res.hv_analytic / mm3;
  j["hypervolume_ratio_to_analytic"] = res.hv_analytic > 0 ? nr.hv_history.back() / res.hv_analytic : 0.0;
  j["front_hypervolume_ratio_to_analytic"] = res.hv_analytic > 0 ? res.hv_front / res.hv_analytic : 0.0;
  if (res.polish) {
    const auto& p = *res.polish;
    j["polish"] = {{"method", "augmented achievement scalarisation per point, continuation at the ends, gap filling (COBYLA, T5.39)"},
                   {"solves", p.solves},
                   {"evaluations", p.evaluations},
                   {"improved", p.improved},
                   {"extended", p.extended},
                   {"inserted", p.inserted},
                   {"failed", p.failed},
                   {"evaluations_per_solve", res.settings.polish_options.evaluations_per_solve},
                   {"wall_s", res.polish_wall_s}};
  }
  j["generations_to_99_9_percent_hv"] = res.generations_to_999;
  j["evaluations_to_99_9_percent_hv"] = res.evaluations_to_999;

  j["working_point"] = {{"H_m_kA_per_m", s.spec.H_m / common::units::kA_per_m},
                        {"B_m_T", s.spec.B_m},
                        {"source", s.working_point_from_line ? "maximum-energy point of the magnet's line"
                                                             : "H_m_kA_per_m, B_m_T from the case"},
                        {"magnet_material", s.magnet_material},
                        {"Br_T", s.line.Br},
                        {"mu_r", s.line.mu_r},
                        {"Hc_kA_per_m", s.line.Hc() / common::units::kA_per_m}};
  j["settings"] = {
      {"B_g_T_min", s.bounds.B_g.lo}, {"B_g_T_max", s.bounds.B_g.hi},
      {"J_A_per_mm2_min", s.bounds.J.lo / Apmm2}, {"J_A_per_mm2_max", s.bounds.J.hi / Apmm2},
      {"l_m_mm_min", s.bounds.l_m.lo / mm}, {"l_m_mm_max", s.bounds.l_m.hi / mm},
      {"l_mm_min", s.bounds.l.lo / mm}, {"l_mm_max", s.bounds.l.hi / mm},
      {"F_N", s.spec.F}, {"s_mm", s.spec.s / mm}, {"c_mm", s.spec.c / mm}, {"P_max_W", s.spec.P_max},
      {"N", s.spec.N}, {"rho_ohm_m", s.spec.rho},
      {"population", s.nsga.population}, {"crossover_fraction", s.nsga.crossover_fraction},
      {"function_tolerance", s.nsga.function_tolerance}, {"constraint_tolerance", s.nsga.constraint_tolerance},
      {"max_generations", s.nsga.max_generations}, {"stall_generations", s.nsga.stall_generations},
      {"eta_c", s.nsga.eta_c}, {"eta_m", s.nsga.eta_m}, {"mutation_probability", s.nsga.mutation_probability},
      {"objective_max_mm", {s.limits.r / mm, s.limits.g / mm, s.limits.r_m / mm}},
      {"B_limit_T", s.B_limit},
      {"stator_flux", s.stator_flux == StatorFlux::Remanence ? "remanence" : "working_point"},
      {"selection", rule_name(s.selection)},
      {"select_near_mm", {s.select_near[0] / mm, s.select_near[1] / mm, s.select_near[2] / mm}},
      {"round_to_mm", s.round_to_mm}, {"family_rule", family_name(s.family)}};

  const auto& sel = res.front[res.selected];
  j["selection"] = {{"rule", rule_name(s.selection)}, {"family_rule", family_name(s.family)},
                    {"round_to_mm", s.round_to_mm}, {"row", res.selected}};
  j["selected"] = design_json(sel.design, sel.stator);
  const auto& rd = res.rounded;
  j["selected_rounded"] = {{"geometry", geometry_json(rd.geo)},
                           {"J_required_A_per_mm2", rd.J_required / Apmm2},
                           {"forward_at_design_J", forward_json(rd.at_design_J)},
                           {"forward_at_required_J", forward_json(rd.at_required_J)},
                           {"feasible", rd.feasible},
                           {"note", rd.note}};
  j["cvca"] = cvca_json(res.cvca);
  j["cvca_toml"] = cvca_toml_text(res.cvca);
  j["cvca_warnings"] = res.cvca_warnings;
  j["stator"] = {{"Phi_Wb", res.cvca_stator.Phi},
                 {"flux", s.stator_flux == StatorFlux::Remanence ? "remanence B_r pi r_m^2" : "working point B_m pi r_m^2"},
                 {"B_core_T", res.cvca_stator.B_core},
                 {"B_pole_side_T", res.rounded.at_design_J.B_g},
                 {"B_limit_T", s.B_limit},
                 {"pole_side_above_limit", res.rounded.at_design_J.B_g > s.B_limit}};

  const auto& t3 = res.table3;
  j["table3"] = {
      {"paper", geometry_json(t3.geo)},
      {"B_g_T_from_force_eq4", t3.B_g_from_force},
      {"B_g_T_from_ampere_eq5", t3.B_g_from_ampere},
      {"B_g_T_from_gauss_eq6", t3.B_g_from_gauss},
      {"P_W_eq13", t3.P},
      {"H_m_kA_per_m_needed_eq5", t3.H_m_needed / common::units::kA_per_m},
      {"B_m_T_needed_eq6", t3.B_m_needed},
      {"l_m_mm_needed_eq5", t3.l_m_needed / mm},
      {"r_mm_needed_for_r_m_le_r", t3.r_needed_for_rm_le_r / mm},
      {"forward_on_magnet_line", forward_json(t3.forward)},
      {"analytic_front_r_mm_at_table3_g", t3.front_r_at_g / mm},
      {"selected_minus_table3_mm", {(sel.design.r - t3.geo.r) / mm, (sel.design.g - t3.geo.g) / mm,
                                    (sel.design.r_m - t3.geo.r_m) / mm}}};
  return j.dump(2) + "\n";
}

// ---- pareto.png -------------------------------------------------------------------------------

std::vector<unsigned char> pareto_png(const OptimizeResult& res) {
  using plot::Color;
  using plot::Series;
  using plot::Style;
  // Series: legend name, x, y, colour, size (marker radius / line width [px]), style.
  const auto& s = res.settings;
  const Color front_c{31, 119, 180}, exact_c{40, 40, 40}, sel_c{214, 39, 40}, rnd_c{255, 127, 14},
      paper_c{44, 160, 44};
  Series pts{fmt::format("NSGA-II front ({} designs)", res.front.size()), {}, {}, front_c, 2.2, Style::Dots};
  Series pts2 = pts;
  pts2.x.clear();
  for (const auto& row : res.front) {
    pts.x.push_back(row.design.g / mm);
    pts.y.push_back(row.design.r / mm);
    pts2.x.push_back(row.design.r / mm);
    pts2.y.push_back(row.design.r_m / mm);
  }
  pts2.y.clear();
  for (const auto& row : res.front) pts2.y.push_back(row.design.r_m / mm);
  Series exact{"exact front (T5.29), r_m = r", {}, {}, exact_c, 1.4, Style::Line};
  const auto ef = cvca_reference_front(s.spec, s.bounds, s.limits, 400);
  for (std::size_t i = 0; i < ef.size() / 3; ++i) {
    exact.x.push_back(ef[3 * i + 1] / mm);
    exact.y.push_back(ef[3 * i] / mm);
  }
  const auto& d = res.front[res.selected].design;
  const auto& q = res.rounded.geo;
  const auto& t3 = res.table3.geo;
  Series sel{fmt::format("selected ({})", rule_name(s.selection)), {d.g / mm}, {d.r / mm}, sel_c, 6, Style::Disc};
  Series rnd{"selected, rounded to mm", {q.g / mm}, {q.r / mm}, rnd_c, 5, Style::Square};
  Series paper{"paper, Table 3", {t3.g / mm}, {t3.r / mm}, paper_c, 7, Style::Cross};

  plot::Panel p1;
  p1.title = "Pareto front: core radius over air gap";
  p1.xlabel = "air gap g [mm]";
  p1.ylabel = "core radius r [mm]";
  p1.series = {exact, pts, sel, rnd, paper};

  plot::Panel p2;
  p2.title = "Pareto front: magnet radius over core radius";
  p2.xlabel = "core radius r [mm]";
  p2.ylabel = "magnet radius r_m [mm]";
  double hi = 0;
  for (double v : pts2.x) hi = std::max(hi, v);
  Series diag{"r_m = r (constraint g7)", {0, hi * 1.05}, {0, hi * 1.05}, Color{150, 150, 150}, 1.2, Style::Dashed};
  Series sel2{"", {d.r / mm}, {d.r_m / mm}, sel_c, 6, Style::Disc};
  Series rnd2{"", {q.r / mm}, {q.r_m / mm}, rnd_c, 5, Style::Square};
  Series paper2{"", {t3.r / mm}, {t3.r_m / mm}, paper_c, 7, Style::Cross};
  pts2.name = "";
  p2.series = {diag, pts2, sel2, rnd2, paper2};

  plot::Figure fig;
  fig.panels = {p1, p2};
  fig.width = 1400;
  fig.height = 620;
  return detail::figure_png(fig, "pareto.png");
}

void write_optimize_outputs(const OptimizeResult& res, common::OutputDir& out, const std::string& prefix) {
  out.write_text(prefix + "pareto.csv", pareto_csv_text(res));
  out.write_text(prefix + "optimize.json", optimize_json_text(res));
  const auto png = pareto_png(res);
  out.write(prefix + "pareto.png", [&](std::ostream& os) {
    os.write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
  });
}

}  // namespace vca::design
