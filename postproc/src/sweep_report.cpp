// table.csv and sweep.json of a sweep (issue 4; column and key names are a contract).
#include <vca/postproc/sweep.hpp>

#include <nlohmann/json.hpp>

#include <vca/common/units.hpp>
#include <vca/solver/blas_info.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

namespace vca::postproc {

namespace {

using common::units::mm;

const std::vector<std::string> columns = {
    "x_mm",           "I_A",          "F_lorentz_N",       "F_stress_N",       "F_virtual_N",
    "K_N_per_A",      "psi_Wb",       "L_inc_mH",          "L_app_mH",         "kB_Vs_per_m",
    "B_max_iron_T",   "B_avg_max_iron_T", "sat_fraction",  "psi_magnet_Wb",    "kB_exact_Vs_per_m",
    "coenergy_J",     "energy_J",     "newton_iterations", "Bm_min_T",         "Hm_min_kA_per_m",
    "demag_ok",       "F_stress_raw_N", "saturated",      "sat_region_fraction", "status"};

std::vector<double> row_values(const SweepRow& r) {
  return {r.x / mm,
          r.I,
          r.F_lorentz,
          r.F_stress,
          r.F_virtual,
          r.K,
          r.psi,
          r.L_inc / common::units::mH,
          r.L_app / common::units::mH,
          r.kB,
          r.sat.B_max_iron_T,
          r.sat.B_avg_max_iron_T,
          r.sat.sat_fraction,
          r.psi_magnet,
          r.kB_exact,
          r.coenergy,
          r.energy,
          static_cast<double>(r.newton_iterations),
          r.sat.Bm_min_T,
          r.sat.Hm_min_A_per_m / common::units::kA_per_m,
          r.sat.demag_ok ? 1.0 : 0.0,
          r.F_stress_raw,
          r.ok() ? (r.sat.saturated ? 1.0 : 0.0) : std::numeric_limits<double>::quiet_NaN(),
          r.sat.sat_region_fraction,
          static_cast<double>(r.status)};
}

// NaN is not valid JSON: null instead.
nlohmann::ordered_json num(double v) { return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(); }
nlohmann::ordered_json point_mm(const mesh::Point& p) { return {p.x() / mm, p.y() / mm}; }

struct Range {
  double min = std::numeric_limits<double>::infinity(), max = -std::numeric_limits<double>::infinity(), sum = 0;
  std::size_t n = 0, i_min = 0, i_max = 0;
  void add(double v, std::size_t i) {
    if (!std::isfinite(v)) return;
    if (v < min) min = v, i_min = i;
    if (v > max) max = v, i_max = i;
    sum += v;
    ++n;
  }
  nlohmann::ordered_json json(double scale = 1) const {
    if (n == 0) return {{"min", nullptr}, {"mean", nullptr}, {"max", nullptr}};
    return {{"min", min / scale}, {"mean", sum / static_cast<double>(n) / scale}, {"max", max / scale}};
  }
};

// A sweep that moves regions (T3.20) adds the moving body's force columns.
const std::vector<std::string> moving_columns = {"F_body_N", "F_body_virtual_N", "F_detent_N"};

std::vector<std::string> table_columns(const SweepResult& r) {
  std::vector<std::string> c = columns;
  if (!r.moving.empty()) c.insert(c.end(), moving_columns.begin(), moving_columns.end());
  return c;
}

std::vector<double> table_row(const SweepResult& r, const SweepRow& row) {
  std::vector<double> v = row_values(row);
  if (!r.moving.empty()) v.insert(v.end(), {row.F_body, row.F_body_virtual, row.F_detent});
  return v;
}

}  // namespace

common::CsvTable sweep_table(const SweepResult& r) {
  common::CsvTable t;
  t.columns = table_columns(r);
  for (const auto& row : r.rows) t.rows.push_back(table_row(r, row));
  return t;
}

common::CsvTable sweep_table(const SweepResult& r, std::size_t k) {
  common::CsvTable t;
  t.columns = table_columns(r);
  for (std::size_t i = 0; i < r.x.size(); ++i) t.rows.push_back(table_row(r, r.row(k, i)));
  return t;
}

namespace {
nlohmann::ordered_json sweep_json(const SweepResult& r) {
  nlohmann::ordered_json j;
  j["case"] = r.case_name;
  j["case_file"] = r.case_file;
  j["coil"] = {{"name", r.coil_name},
               {"reference_direction", r.coil_sign > 0 ? "+phi" : "-phi"},
               {"model", r.coil_model}};
  j["positions"] = r.x.size();
  nlohmann::ordered_json xs = nlohmann::ordered_json::array();
  for (double x : r.x) xs.push_back(x / mm);
  j["x_mm"] = xs;
  j["currents_A"] = r.currents;
  const mesh::TriMesh& m = *r.mesh;
  j["mesh"] = {{"triangles", m.num_triangles()},
               {"nodes", m.nodes.size()},
               {"vertices", m.num_vertices},
               {"element_order", m.order},
               {"dofs", r.dofs},
               {"meshed_once", r.moving.empty()}};
  if (!r.moving.empty()) {
    // (T3.20) The moving body's force per position (first current) and how it was computed.
    nlohmann::ordered_json mv;
    mv["regions"] = r.moving;
    nlohmann::ordered_json fb = nlohmann::ordered_json::array(), fv = nlohmann::ordered_json::array(),
                           fd = nlohmann::ordered_json::array();
    for (std::size_t i = 0; i < r.x.size(); ++i) {
      fb.push_back(num(r.row(0, i).F_body));
      fv.push_back(num(r.row(0, i).F_body_virtual));
      fd.push_back(num(r.row(0, i).F_detent));
    }
    mv["F_body_N"] = fb;
    mv["F_body_virtual_N"] = fv;
    mv["F_detent_N"] = fd;
    mv["method"] = "each position meshed at x (the moving regions shifted); F_body by the weighted stress tensor on a "
                   "band around the moving body, F_body_virtual by virtual work of a deformed mesh, F_detent with the "
                   "coil current zero; K = (F_body - F_detent) / I; F_virtual_N = F_body_virtual_N (docs/theory.md "
                   "T3.19, T3.20)";
    j["moving"] = mv;
  }
  const auto& o = r.solver_options;
  j["solver"] = {{"residual_tol", o.newton.rtol_residual},
                 {"update_tol", o.newton.rtol_update},
                 {"max_newton_iterations", o.newton.max_iterations},
                 {"line_search", o.newton.line_search},
                 {"linear_solver", r.linear_solver},
                 {"blas", solver::blas_description()}};
  const auto& p = r.post;
  j["postproc"] = {{"B_knee_T", p.B_knee ? nlohmann::ordered_json(*p.B_knee) : nlohmann::ordered_json("material")},
                   {"disc_diameter_mm", p.disc_diameter / mm},
                   {"sample_spacing_mm", p.spacing() / mm},
                   {"stress_band_mm", p.stress_band / mm},
                   {"demag_margin", p.demag_margin},
                   {"block_positions", p.block_positions},
                   {"extrapolate", p.extrapolate},
                   {"virtual_work", "three-point differences of W' at constant current (second order, one-sided at the ends)"},
                   {"kB", "three-point differences of psi_magnet (coil current zero)"}};
  j["threads"] = r.threads;
  j["blocks"] = r.blocks;
  j["wall_s"] = r.timings.wall;
  const auto& T = r.timings;
  const double npos = static_cast<double>(r.rows.size());
  j["timings_s"] = {{"note", "thread-seconds summed over all positions; wall_s is the elapsed time"},
                    {"mesh", T.mesh},
                    {"setup", T.setup},
                    {"magnet_solve", T.magnet_solve},
                    {"solve", T.solve},
                    {"assembly", T.assembly},
                    {"factorization", T.factorization},
                    {"triangular_solves", T.triangular},
                    {"stress_tensor", T.stress},
                    {"inductance", T.inductance},
                    {"saturation", T.saturation}};
  j["per_position_ms"] = {{"solve", 1e3 * T.solve / npos},
                          {"stress_tensor", 1e3 * T.stress / npos},
                          {"inductance", 1e3 * T.inductance / npos},
                          {"saturation", 1e3 * T.saturation / npos},
                          {"total", 1e3 * (T.solve + T.stress + T.inductance + T.saturation) / npos}};
  nlohmann::ordered_json its = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < r.currents.size(); ++k) {
    nlohmann::ordered_json a = nlohmann::ordered_json::array();
    for (std::size_t i = 0; i < r.x.size(); ++i) a.push_back(r.row(k, i).newton_iterations);
    its.push_back(a);
  }
  j["newton_iterations"] = its;

  // Summary per current and overall.
  nlohmann::ordered_json per = nlohmann::ordered_json::array();
  double worst_frac = -1, worst_avg = -1, worst_ptw = -1, worst_Bm = std::numeric_limits<double>::infinity();
  const SweepRow *r_frac = nullptr, *r_avg = nullptr, *r_ptw = nullptr, *r_Bm = nullptr;
  bool demag_ok = true;
  for (std::size_t k = 0; k < r.currents.size(); ++k) {
    Range K, Li, La, F, dS, dV, kBd;
    double Fscale = 0;
    for (std::size_t i = 0; i < r.x.size(); ++i) Fscale = std::max(Fscale, std::abs(r.row(k, i).F_lorentz));
    for (std::size_t i = 0; i < r.x.size(); ++i) {
      const SweepRow& row = r.row(k, i);
      K.add(row.K, i);
      Li.add(row.L_inc, i);
      La.add(row.L_app, i);
      F.add(row.F_lorentz, i);
      if (Fscale > 0) {
        dS.add(std::abs(row.F_stress - row.F_lorentz) / Fscale, i);
        dV.add(std::abs(row.F_virtual - row.F_lorentz) / Fscale, i);
      }
      if (row.K != 0) kBd.add(std::abs(row.kB - row.K) / std::abs(row.K), i);
      if (row.sat.sat_fraction > worst_frac) worst_frac = row.sat.sat_fraction, r_frac = &row;
      if (row.sat.B_avg_max_iron_T > worst_avg) worst_avg = row.sat.B_avg_max_iron_T, r_avg = &row;
      if (row.sat.B_max_iron_T > worst_ptw) worst_ptw = row.sat.B_max_iron_T, r_ptw = &row;
      if (row.sat.Bm_min_T < worst_Bm) worst_Bm = row.sat.Bm_min_T, r_Bm = &row;
      demag_ok = demag_ok && row.sat.demag_ok;
    }
    nlohmann::ordered_json s;
    s["I_A"] = r.currents[k];
    s["K_N_per_A"] = K.json();
    s["L_inc_mH"] = Li.json(common::units::mH);
    s["L_app_mH"] = La.json(common::units::mH);
    s["F_lorentz_N"] = F.json();
    s["max_abs_F_stress_minus_F_lorentz_over_max_F"] = dS.n ? num(dS.max) : nullptr;
    s["max_abs_F_virtual_minus_F_lorentz_over_max_F"] = dV.n ? num(dV.max) : nullptr;
    s["max_abs_kB_minus_K_over_K"] = kBd.n ? num(kBd.max) : nullptr;
    per.push_back(s);
  }
  nlohmann::ordered_json summary;
  summary["per_current"] = per;
  if (r_frac && r_avg && r_ptw)
    summary["worst_saturation"] = {
        {"sat_fraction", worst_frac},
        {"sat_fraction_at_x_mm", r_frac->x / mm},
        {"sat_fraction_at_I_A", r_frac->I},
        {"B_avg_max_iron_T", worst_avg},
        {"B_avg_max_at_x_mm", r_avg->x / mm},
        {"B_avg_max_region", r_avg->sat.B_avg_max_region},
        {"B_max_iron_T_pointwise", worst_ptw},
        {"B_max_at_x_mm", r_ptw->x / mm},
        {"note", "the pointwise maximum sits at re-entrant iron corners and grows under refinement: "
                 "the verdict uses sat_fraction and the disc-averaged maximum"}};
  else
    summary["worst_saturation"] = nullptr;  // no iron
  if (r_avg) {
    nlohmann::ordered_json regions = nlohmann::ordered_json::array();
    for (const auto& ir : r_avg->sat.iron)
      regions.push_back({{"region", ir.region},
                         {"material", ir.material},
                         {"B_knee_T", ir.B_knee_T},
                         {"volume_mm3", ir.volume_m3 / common::units::mm3},
                         {"fraction_above_knee", ir.fraction_above_knee},
                         {"B_mean_T", ir.B_mean_T},
                         {"B_avg_max_T", ir.B_avg_max_T},
                         {"B_avg_max_at_mm", point_mm(ir.B_avg_max_at)},
                         {"B_max_T_pointwise", ir.B_max_T},
                         {"B_max_at_mm", point_mm(ir.B_max_at)}});
    summary["iron_regions_at_worst_position"] = regions;
  }
  if (r_Bm && !r_Bm->sat.magnets.empty()) {
    nlohmann::ordered_json mags = nlohmann::ordered_json::array();
    for (const auto& mr : r_Bm->sat.magnets)
      mags.push_back({{"region", mr.region},
                      {"material", mr.material},
                      {"x_mm", r_Bm->x / mm},
                      {"I_A", r_Bm->I},
                      {"Bd_mean_T", mr.Bd_mean_T},
                      {"Bd_avg_min_T", mr.Bd_avg_min_T},
                      {"Bd_avg_min_at_mm", point_mm(mr.Bd_avg_min_at)},
                      {"Hd_at_min_kA_per_m", mr.Hd_at_min_A_per_m / common::units::kA_per_m},
                      {"H_knee_kA_per_m", mr.has_knee ? num(mr.H_knee_A_per_m / common::units::kA_per_m) : nullptr},
                      {"Hd_limit_kA_per_m", mr.has_knee ? num(mr.Hd_limit_A_per_m / common::units::kA_per_m) : nullptr},
                      {"Bd_min_T_pointwise", mr.Bd_min_T},
                      {"Bd_min_at_mm", point_mm(mr.Bd_min_at)},
                      {"demag_ok", mr.demag_ok}});
    summary["magnets_at_worst_position"] = mags;
  }
  summary["demag_ok"] = demag_ok;
  j["summary"] = summary;

  // (T3.16) The one saturation verdict over the sweep: saturated if any solved position is.
  {
    const SweepRow* worst = nullptr;
    std::size_t n_sat = 0;
    for (const auto& row : r.rows) {
      if (!row.ok() || row.sat.iron.empty()) continue;
      n_sat += row.sat.saturated ? 1 : 0;
      if (!worst || row.sat.sat_region_fraction > worst->sat.sat_region_fraction) worst = &row;
    }
    nlohmann::ordered_json v;
    v["saturated"] = n_sat > 0;
    v["threshold"] = r.post.sat_threshold;
    v["positions_saturated"] = n_sat;
    v["worst_region"] = worst ? nlohmann::ordered_json(worst->sat.sat_region) : nlohmann::ordered_json();
    v["worst_x_mm"] = worst ? num(worst->x / mm) : nlohmann::ordered_json();
    v["worst_I_A"] = worst ? num(worst->I) : nlohmann::ordered_json();
    v["worst_fraction"] = worst ? num(worst->sat.sat_region_fraction) : nlohmann::ordered_json();
    v["definition"] = "an iron region is saturated when more than `threshold` of its volume has a disc-averaged "
                      "|B| above its material's knee (docs/theory.md T3.16); the pointwise maximum never decides";
    j["saturation"] = {{"verdict", v}};
  }
  // Failed positions (status != 0): the sweep went on without them.
  nlohmann::ordered_json failed = nlohmann::ordered_json::array();
  for (const auto& row : r.rows)
    if (!row.ok())
      failed.push_back({{"x_mm", row.x / mm}, {"I_A", row.I}, {"status", row.status}, {"reason", row.reason}});
  j["failed"] = failed;
  j["positions_failed"] = failed.size();
  // (T3.17) Estimated discretisation error per quantity; null when [sweep] error_estimate = false.
  if (r.error_estimate) {
    const SweepErrorEstimate& e = *r.error_estimate;
    std::vector<double> ex;
    for (double x : e.x) ex.push_back(x / mm);
    nlohmann::ordered_json q = nlohmann::ordered_json::object(), at = nlohmann::ordered_json::object();
    const std::map<std::string, std::string> key = {{"F_lorentz", "F_lorentz_N"}, {"psi", "psi_Wb"},
                                                    {"L_inc", "L_inc_mH"},      {"L_app", "L_app_mH"},
                                                    {"K", "K_N_per_A"},         {"psi_magnet", "psi_magnet_Wb"}};
    for (const auto& qe : e.quantities) {
      const std::string& k = key.at(qe.name);
      q[k] = qe.samples ? num(qe.max_rel) : nullptr;
      at[k] = qe.samples ? num(qe.x / mm) : nullptr;
    }
    j["error_estimate"] = {{"method", e.method},
                           {"max_rel_error", q},
                           {"at_x_mm", at},
                           {"positions_x_mm", ex},
                           {"mesh_scale", e.mesh_scale},
                           {"dofs", e.dofs},
                           {"dofs_fine", e.dofs_fine},
                           {"wall_s", e.wall}};
  } else {
    j["error_estimate"] = nullptr;
  }
  return j;
}
}  // namespace

std::string sweep_report(const SweepResult& r) { return sweep_json(r).dump(2) + "\n"; }

void write_sweep_outputs(common::OutputDir& out, const std::string& prefix, const SweepResult& r) {
  out.write(prefix + "table.csv", [&](std::ostream& os) { common::write_csv(os, sweep_table(r)); });
  if (r.currents.size() > 1)
    for (std::size_t k = 0; k < r.currents.size(); ++k)
      out.write(prefix + "table_I" + std::to_string(k + 1) + ".csv",
                [&](std::ostream& os) { common::write_csv(os, sweep_table(r, k)); });
  out.write_text(prefix + "sweep.json", sweep_report(r));
  if (r.currents.size() > 1) {
    out.write(prefix + "maps.csv", [&](std::ostream& os) { common::write_csv(os, map_table(r), 17); });
    out.write_text(prefix + "maps.json", map_report(r));
  }
}

}  // namespace vca::postproc
