// The sections of report.html. Numbers are printed from the JSON/CSV that the stages wrote (the
// key's unit is the printed unit); nothing is recomputed here.
#include "sections.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "html.hpp"

namespace vca::report::section {

namespace {

using html::at;
using html::esc;
using html::num;
using nlohmann::json;

std::string figs_block(const std::string& figs) { return fmt::format("<div class=\"figs\">{}</div>\n", figs); }

std::string str(const json* v) {
  if (!v || v->is_null()) return "n/a";
  return v->is_string() ? esc(v->get<std::string>()) : num(v);
}

/// The first non-null of several pointers into several documents.
const json* first(std::initializer_list<std::pair<const json*, const char*>> tries) {
  for (const auto& [doc, ptr] : tries) {
    if (!doc || doc->is_null()) continue;
    if (const json* v = at(*doc, ptr); v && !v->is_null()) return v;
  }
  return nullptr;
}

std::string list_items(const json* arr) {
  if (!arr || !arr->is_array() || arr->empty()) return "";
  std::string o = "<ul>";
  for (const auto& e : *arr) o += fmt::format("<li>{}</li>", e.is_string() ? esc(e.get<std::string>()) : esc(e.dump()));
  return o + "</ul>";
}

std::string verdict_badge(const json* v) {
  if (!v || !v->is_string()) return "<span class=\"na\">n/a</span>";
  const std::string s = v->get<std::string>();
  return fmt::format("<span class=\"{}\">{}</span>", s == "PASS" ? "pass" : "fail", esc(s));
}

/// The candidate of a verify.json that stands for its design: the passing one, else the closest.
const json* verify_candidate(const json& v) {
  if (const json* b = at(v, "/best_passing"); b && b->is_object()) return b;
  if (const json* b = at(v, "/closest_to_passing"); b && b->is_object()) return b;
  if (const json* b = at(v, "/candidates/0"); b && b->is_object()) return b;
  return nullptr;
}

std::string candidate_rows(const std::string& who, const json* cand) {
  if (!cand) return fmt::format("<tr><td>{}</td><td colspan=\"6\" class=\"na\">not available</td></tr>\n", who);
  return fmt::format("<tr><td>{}<br><span class=\"small\">{}</span></td><td>{}</td><td>{}{}</td><td>{}</td><td>{}</td>"
                     "<td>{}</td><td>{}</td></tr>\n",
                     who, str(at(*cand, "/label")), verdict_badge(at(*cand, "/verdict")), list_items(at(*cand, "/details")),
                     list_items(at(*cand, "/warnings")), num(at(*cand, "/F_min_N")), num(at(*cand, "/F_fea_over_analytic"), 3),
                     num(at(*cand, "/sat_fraction_max"), 3), num(at(*cand, "/I_A")));
}

/// The paper's design: verify_case/ of a run, or a verification of the case's own design.
const json* paper_design(Document& d) {
  if (!d.verify_case.is_null()) return verify_candidate(d.verify_case);
  if (!d.verify.is_null()) {
    const json* rows = at(d.verify, "/rows");
    if (rows && rows->is_string() && rows->get<std::string>() == "case") return verify_candidate(d.verify);
  }
  return nullptr;
}

/// The recommended design (passes) of a run or a front verification; nullptr if none.
const json* recommended(Document& d) {
  if (const json* r = first({{&d.run, "/verify/recommended"}, {&d.verify, "/best_passing"}}); r && r->is_object())
    return r;
  return nullptr;
}

const json* closest(Document& d) {
  if (const json* r = first({{&d.run, "/verify/closest_to_passing"}, {&d.verify, "/closest_to_passing"}});
      r && r->is_object())
    return r;
  return nullptr;
}

bool front_verified(Document& d) {
  if (!d.run.is_null() && at(d.run, "/verify")) return true;
  const json* rows = at(d.verify, "/rows");
  return rows && !(rows->is_string() && rows->get<std::string>() == "case");
}

}  // namespace

std::string case_requirements(Context& c) {
  Document& d = c.doc;
  std::string o;
  const json* name = first({{&d.run, "/case"}, {&d.sweep, "/case"}, {&d.verify, "/case"}, {&d.mesh, "/case"}});
  const json* file = first({{&d.run, "/case_file"}, {&d.sweep, "/case_file"}});
  std::vector<std::vector<std::string>> rows = {
      {"case", str(name)},
      {"case file", str(file)},
      {"case file SHA-256",
       c.case_sha256.empty() ? "<span class=\"na\">not available</span>"
                             : fmt::format("<code>{}</code> <span class=\"small\">({})</span>", c.case_sha256,
                                           esc(c.case_sha256_source))},
      {"run directory", esc(c.dir_name)}};
  o += html::table({}, rows, "kv");
  // The requirement as the verification applied it, else as the design study states it.
  const json* F = first({{&d.verify, "/settings/F_required_N"}, {&d.verify_case, "/settings/F_required_N"},
                         {&d.optimize, "/settings/F_N"}});
  const json* P = first({{&d.verify, "/settings/P_max_W"}, {&d.verify_case, "/settings/P_max_W"},
                         {&d.optimize, "/settings/P_max_W"}});
  const json* s = first({{&d.optimize, "/settings/s_mm"}});
  const json* cl = first({{&d.optimize, "/settings/c_mm"}});
  const json* thr = first({{&d.verify, "/settings/sat_threshold"}, {&d.sweep, "/saturation/verdict/threshold"},
                           {&d.solve, "/saturation/threshold"}});
  const json* knee = first({{&d.sweep, "/postproc/B_knee_T"}});
  const json* margin = first({{&d.sweep, "/postproc/demag_margin"}});
  std::string stroke = "n/a";
  if (const json* xs = at(d.sweep, "/x_mm"); xs && xs->is_array() && !xs->empty())
    stroke = fmt::format("{} .. {} mm ({} positions)", num(&xs->front()), num(&xs->back()), xs->size());
  o += "<h3>Requirements</h3>\n";
  o += html::table({"requirement", "value", "source"},
                   {{"force F over the whole stroke", F ? fmt::format("&ge; {} N", num(F)) : "n/a",
                     "[design] F_N (paper g3), as vca verify applies it"},
                    {"stroke s", s ? fmt::format("{} mm", num(s)) : "n/a", "[design] s_mm (g4)"},
                    {"coil clearance c", cl ? fmt::format("{} mm", num(cl)) : "n/a", "[design] c_mm (g5)"},
                    {"coil power P", P ? fmt::format("&le; {} W", num(P)) : "n/a", "[design] P_max_W (g6)"},
                    {"iron saturation", thr ? fmt::format("&le; {} of each region above its knee", num(thr)) : "n/a",
                     "[postproc] sat_threshold (T3.16)"},
                    {"iron knee", knee ? fmt::format("{}{}", str(knee), knee->is_number() ? " T" : " (per material)") : "n/a",
                     "[postproc] B_knee_T"},
                    {"magnet demagnetisation margin", margin ? num(margin) : "n/a", "[postproc] demag_margin (T3.13)"},
                    {"sweep positions", stroke, "[sweep]"}});
  if (const json* coils = at(d.solve, "/coils"); coils && coils->is_array() && !coils->empty()) {
    o += "<h3>Operating point of the single solve</h3>\n";
    std::vector<std::vector<std::string>> cr;
    for (const auto& co : *coils)
      cr.push_back({str(at(co, "/name")), num(at(co, "/turns")), num(at(co, "/current_A")), num(at(co, "/J_A_per_mm2")),
                    num(at(co, "/F_lorentz_N")), num(at(co, "/psi_Wb"))});
    o += fmt::format("<p>At x = {} mm:</p>\n", num(at(d.solve, "/x_mm")));
    o += html::table({"coil", "turns", "I [A]", "J [A/mm&sup2;]", "F_Lorentz [N]", "&psi; [Wb]"}, cr);
  }
  return o;
}

std::string verdicts(Context& c) {
  Document& d = c.doc;
  std::string o;
  if (d.verify.is_null() && d.verify_case.is_null())
    return html::not_available("FEA verification (no verify.json: run vca run or vca verify)");
  o += "<table class=\"verdicts\"><thead><tr><th>design</th><th>verdict</th><th>reasons</th><th>min F [N]</th>"
       "<th>F_FEA / F_analytic</th><th>max saturated fraction</th><th>I [A]</th></tr></thead><tbody>\n";
  o += candidate_rows("the paper's design (the case's [cvca])", paper_design(d));
  if (front_verified(d)) {
    if (const json* r = recommended(d)) {
      o += candidate_rows("recommended design (passes)", r);
    } else {
      o += "<tr><td>recommended design</td><td colspan=\"6\"><strong>none</strong>: no verified design of the front "
           "passes, so nothing is recommended</td></tr>\n";
      if (const json* cl = closest(d)) o += candidate_rows("closest to passing", cl);
    }
  }
  o += "</tbody></table>\n";
  const json* counts = first({{&d.verify, "/counts"}});
  if (counts && front_verified(d)) {
    o += fmt::format("<p>Front verification: {} candidates, {} verified, <strong>{} pass</strong>, {} fail. "
                     "Failures by reason (a candidate may have several):</p>\n",
                     num(at(*counts, "/candidates")), num(at(*counts, "/verified")), num(at(*counts, "/pass")),
                     num(at(*counts, "/fail")));
    std::vector<std::vector<std::string>> rr;
    if (const json* by = at(*counts, "/fail_by_reason"); by && by->is_object())
      for (const auto& [k, v] : by->items()) rr.push_back({esc(k), num(&v)});
    o += html::table({"reason", "candidates"}, rr);
  }
  if (const json* rule = first({{&d.verify, "/recommendation_rule"}}))
    o += fmt::format("<p class=\"small\">Recommendation rule: {}.</p>\n", str(rule));
  return o;
}

std::string pareto(Context& c) {
  Document& d = c.doc;
  std::string o;
  if (!d.optimize.is_null())
    o += fmt::format("<p>NSGA-II on the analytic circuit: {} generations, {} evaluations, {} designs on the front, "
                     "hypervolume {} {} (seed {}).</p>\n",
                     num(at(d.optimize, "/generations")), num(at(d.optimize, "/evaluations")),
                     num(at(d.optimize, "/front_size")), num(at(d.optimize, "/hypervolume")),
                     str(at(d.optimize, "/hypervolume_unit")), num(at(d.optimize, "/seed")));
  std::string figs;
  if (d.verify_dir != "-")
    figs += d.figure(d.verify_dir + "verified_front.png",
                     "The front with the FEA verdict of each verified design (colours: PASS / FAIL by reason)");
  if (d.optimize_dir != "-") figs += d.figure(d.optimize_dir + "pareto.png", "The Pareto front of the analytic model");
  if (figs.empty()) return o + html::not_available("Pareto front (no optimize/ or verify/ output)");
  return o + figs_block(figs);
}

std::string geometry(Context& c) {
  Document& d = c.doc;
  std::string o;
  struct Col {
    std::string who;
    const json* g;
  };
  std::vector<Col> cols;
  if (const json* p = paper_design(d)) cols.push_back({"paper's design", at(*p, "/geometry_mm")});
  if (const json* r = recommended(d)) cols.push_back({"recommended", at(*r, "/geometry_mm")});
  else if (const json* cl = closest(d); cl && front_verified(d)) cols.push_back({"closest to passing", at(*cl, "/geometry_mm")});
  static const std::vector<std::pair<const char*, const char*>> dims = {
      {"r", "iron core radius r"},          {"g", "radial air gap g"},        {"r_m", "magnet radius r_m"},
      {"l_m", "magnet length l_m"},         {"l", "pole-piece thickness l"}, {"x1", "bottom plate thickness x1"},
      {"x2", "outer shell thickness x2"}, {"x3", "lower yoke height x3"}};
  if (!cols.empty()) {
    std::vector<std::string> head = {"dimension [mm]"};
    for (const auto& col : cols) head.push_back(esc(col.who));
    std::vector<std::vector<std::string>> rows;
    for (const auto& [k, label] : dims) {
      std::vector<std::string> r = {label};
      for (const auto& col : cols) r.push_back(col.g ? num(at(*col.g, fmt::format("/{}", k))) : "n/a");
      rows.push_back(r);
    }
    o += html::table(head, rows);
  } else {
    o += html::not_available("dimensions (no verification of the case's design)");
  }
  // A drawing of the geometry, if a stage wrote one.
  for (const char* f : {"geometry.png", "mesh/geometry.png", "maps/geometry.png"})
    o += d.figure(f, "Geometry");
  if (!d.mesh.is_null()) {
    o += fmt::format("<p>Mesh at x = {} mm: {} triangles, {} nodes (P{}), minimum angle {}&deg;.</p>\n",
                     num(at(d.mesh, "/x_mm")), num(at(d.mesh, "/triangles")), num(at(d.mesh, "/nodes")),
                     num(at(d.mesh, "/element_order")), num(at(d.mesh, "/min_angle_deg"), 3));
    if (const json* regs = at(d.mesh, "/regions"); regs && regs->is_array()) {
      std::vector<std::vector<std::string>> rows;
      for (const auto& r : *regs)
        rows.push_back({str(at(r, "/name")), str(at(r, "/material")), num(at(r, "/area_mm2")),
                        num(at(r, "/volume_mm3")), num(at(r, "/triangles"))});
      o += html::table({"region", "material", "area [mm&sup2;]", "volume [mm&sup3;]", "triangles"}, rows);
    }
  }
  return o;
}

std::string fields(Context& c) {
  Document& d = c.doc;
  std::string o;
  if (const json* t = first({{&d.render, "/saturation/title"}})) o += fmt::format("<p>{}</p>\n", str(t));
  std::string figs;
  if (d.render_dir != "-") {
    const json* x = first({{&d.render, "/x_mm"}});
    const std::string at_x = x ? fmt::format(" at x = {} mm", num(x)) : "";
    figs += d.figure(d.render_dir + "flux_density.png", "|B| and flux lines" + at_x);
    figs += d.figure(d.render_dir + "saturation.png", "Iron |B| / B_knee, hatched above the knee" + at_x);
    figs += d.figure(d.render_dir + "flux_density_mirror.png", fmt::format("The full r-z plane{} (as the paper's Fig. 6)", at_x));
  }
  if (figs.empty()) return o + html::not_available("flux-density and saturation images (no render/ output)");
  o += figs_block(figs);
  // The sweep's worst position for saturation (sweep.json's verdict): vca run draws it into
  // render/worst/ when it is not the case's x.
  if (const json* w = first({{&d.sweep, "/saturation/verdict/worst_x_mm"}})) {
    o += fmt::format("<h3>At the sweep's worst position for saturation: x = {} mm</h3>\n<p>{}, {} of its volume "
                     "above the knee (threshold {}); {} of {} positions saturated.</p>\n",
                     num(w), str(at(d.sweep, "/saturation/verdict/worst_region")),
                     num(at(d.sweep, "/saturation/verdict/worst_fraction"), 3),
                     num(at(d.sweep, "/saturation/verdict/threshold")),
                     num(at(d.sweep, "/saturation/verdict/positions_saturated")),
                     num(at(d.sweep, "/positions")));
    std::string wf;
    if (d.render_dir != "-") {
      const std::string wd = d.render_dir + "worst/";
      wf += d.figure(wd + "flux_density.png", fmt::format("|B| and flux lines at x = {} mm (worst position)", num(w)));
      wf += d.figure(wd + "saturation.png", fmt::format("Iron |B| / B_knee at x = {} mm (worst position)", num(w)));
    }
    const json* rx = first({{&d.render, "/x_mm"}});
    if (!wf.empty())
      o += figs_block(wf);
    else if (rx && rx->is_number() && w->is_number() && std::abs(rx->get<double>() - w->get<double>()) < 1e-9)
      o += "<p>That is the position of the images above.</p>\n";
    else
      o += html::not_available("images at the worst position (render/worst/)");
  }
  return o;
}

namespace {

/// Rows of table.csv at about @p n evenly spread positions of the first current.
std::string position_table(const common::CsvTable& t, std::size_t n) {
  static const std::vector<std::pair<const char*, const char*>> cols = {
      {"x_mm", "x [mm]"},
      {"I_A", "I [A]"},
      {"F_lorentz_N", "F Lorentz [N]"},
      {"F_stress_N", "F stress [N]"},
      {"F_virtual_N", "F virtual [N]"},
      {"K_N_per_A", "K [N/A]"},
      {"kB_Vs_per_m", "k_B [V s/m]"},
      {"L_inc_mH", "L_inc [mH]"},
      {"L_app_mH", "L_app [mH]"},
      {"B_avg_max_iron_T", "max disc-avg |B| iron [T]"},
      {"sat_region_fraction", "worst region above knee [-]"},
      {"Bm_min_T", "magnet min B [T]"}};
  const int ci = t.column("I_A");
  std::vector<std::size_t> first_current;
  for (std::size_t i = 0; i < t.rows.size(); ++i)
    if (ci < 0 || t.rows[i][static_cast<std::size_t>(ci)] == t.rows[0][static_cast<std::size_t>(ci)])
      first_current.push_back(i);
  if (first_current.empty()) return html::not_available("table.csv rows");
  std::vector<std::size_t> pick;
  const std::size_t m = first_current.size();
  for (std::size_t k = 0; k < std::min(n, m); ++k) {
    const std::size_t i = n > 1 && m > 1 ? first_current[k * (m - 1) / (std::min(n, m) - 1)] : first_current[0];
    if (pick.empty() || pick.back() != i) pick.push_back(i);
  }
  std::vector<std::string> head;
  std::vector<int> idx;
  for (const auto& [key, label] : cols) {
    const int j = t.column(key);
    if (j < 0) continue;
    idx.push_back(j);
    head.push_back(label);
  }
  std::vector<std::vector<std::string>> rows;
  for (std::size_t i : pick) {
    std::vector<std::string> r;
    for (int j : idx) r.push_back(num(t.rows[i][static_cast<std::size_t>(j)]));
    rows.push_back(r);
  }
  return html::table(head, rows, "num");
}

std::string sweep_figures(Document& d, const std::string& dir, const std::string& who) {
  std::string f;
  f += d.figure(dir + "force.png", who + "F(x) three ways: Lorentz, stress tensor, virtual work (paper Fig. 8)");
  f += d.figure(dir + "force_constant.png", who + "K(x) = F/I and k_B(x) (paper Fig. 9)");
  f += d.figure(dir + "inductance.png", who + "L_inc(x) and L_app(x)");
  f += d.figure(dir + "iron_saturation.png", who + "Iron: max disc-averaged |B| and fraction above the knee per region");
  return f;
}

}  // namespace

std::string sweep(Context& c) {
  Document& d = c.doc;
  if (d.sweep.is_null()) return html::not_available("sweep (no sweep.json)");
  std::string o;
  if (const json* per = at(d.sweep, "/summary/per_current"); per && per->is_array()) {
    std::vector<std::vector<std::string>> rows;
    for (const auto& p : *per)
      rows.push_back({num(at(p, "/I_A")), num(at(p, "/F_lorentz_N/min")), num(at(p, "/F_lorentz_N/max")),
                      num(at(p, "/K_N_per_A/min")), num(at(p, "/K_N_per_A/max")), num(at(p, "/L_inc_mH/min")),
                      num(at(p, "/L_inc_mH/max")), num(at(p, "/max_abs_F_stress_minus_F_lorentz_over_max_F"), 2),
                      num(at(p, "/max_abs_F_virtual_minus_F_lorentz_over_max_F"), 2)});
    o += html::table({"I [A]", "F min [N]", "F max [N]", "K min [N/A]", "K max [N/A]", "L_inc min [mH]",
                      "L_inc max [mH]", "max |F_stress - F_L| / max F", "max |F_virtual - F_L| / max F"},
                     rows, "num");
  }
  const std::string figs = d.sweep_dir == "-" ? "" : sweep_figures(d, d.sweep_dir, "");
  o += figs.empty() ? html::not_available("sweep plots (a sweep written before issue 16)")
                    : figs_block(figs);
  o += "<h3>At a few positions</h3>\n";
  o += d.table ? position_table(*d.table, 6) : html::not_available("table.csv");
  if (!d.rec_sweep.is_null()) {
    o += "<h3>Recommended design</h3>\n";
    const std::string rf = sweep_figures(d, "recommended/sweep/", "Recommended: ");
    o += rf.empty() ? html::not_available("plots of the recommended design's sweep")
                    : figs_block(rf);
  }
  return o;
}

std::string magnet(Context& c) {
  Document& d = c.doc;
  std::string o;
  const json* mags = first({{&d.sweep, "/summary/magnets_at_worst_position"}});
  if (mags && mags->is_array() && !mags->empty()) {
    std::vector<std::vector<std::string>> rows;
    for (const auto& m : *mags)
      rows.push_back({str(at(m, "/region")), str(at(m, "/material")), num(at(m, "/x_mm")), num(at(m, "/Bd_mean_T")),
                      num(at(m, "/Bd_avg_min_T")), num(at(m, "/Hd_at_min_kA_per_m")), num(at(m, "/H_knee_kA_per_m")),
                      num(at(m, "/Hd_limit_kA_per_m")), num(at(m, "/demag_ok"))});
    o += "<p>At the sweep's worst position for the magnet (lowest disc-averaged B.d, T3.13):</p>\n";
    o += html::table({"magnet", "material", "x [mm]", "mean B.d [T]", "min disc-avg B.d [T]", "H.d there [kA/m]",
                      "H_knee [kA/m]", "limit (1 - margin) H_knee [kA/m]", "passes"},
                     rows, "num");
    o += fmt::format("<p>Demagnetisation check over the sweep: <strong>{}</strong>.</p>\n",
                     num(at(d.sweep, "/summary/demag_ok")) == "yes" ? "passed" : "FAILED");
  } else {
    o += html::not_available("magnet operating point (no magnet in the sweep, or no sweep.json)");
  }
  if (d.sweep_dir != "-") o += d.figure(d.sweep_dir + "magnet.png", "Magnet: minimum B.d and H.d against the knee over x");
  return o;
}

namespace {
std::string metrics_table(const json& s) {
  return html::table(
      {"metric", "value"},
      {{"input", fmt::format("{} ({} loop), {} s", str(at(s, "/input_type")), str(at(s, "/loop")), num(at(s, "/duration_s")))},
       {"rise time [s]", num(at(s, "/rise_time_s"))},
       {"overshoot [%]", num(at(s, "/overshoot_pct"))},
       {"settling time [s]", num(at(s, "/settling_time_s"))},
       {"final position [mm]", num(at(s, "/final_position_mm"))},
       {"steady-state error [mm]", num(at(s, "/steady_state_error_mm"))},
       {"peak current [A]", num(at(s, "/peak_current_A"))},
       {"peak amplifier voltage [V]", num(at(s, "/peak_amplifier_voltage_V"))},
       {"final coil temperature [C]", num(at(s, "/final_temperature_C"))}},
      "kv");
}
}  // namespace

std::string dynamics(Context& c) {
  Document& d = c.doc;
  if (d.sim.is_null()) return html::not_available("step response (no sim.json: the case has no [dynamics])");
  std::string o = metrics_table(d.sim);
  if (const json* e = at(d.sim, "/energy_J"); e && e->is_object()) {
    o += "<h3>Energy balance [J]</h3>\n";
    static const std::vector<std::pair<const char*, const char*>> keys = {
        {"electrical_input", "electrical input"},     {"joule", "Joule loss"},
        {"actuator_work", "actuator work"},           {"magnetic_stored_change", "change of stored magnetic energy"},
        {"reluctance_defect", "reluctance defect (paper's EMF, T6.23)"},
        {"kinetic_change", "change of kinetic energy"}, {"spring_change", "change of spring energy"},
        {"damping", "damping"},                       {"load", "external load"},
        {"impact_loss", "impact at the stops"},       {"electrical_residual", "electrical residual"},
        {"mechanical_residual", "mechanical residual"}};
    std::vector<std::vector<std::string>> rows;
    for (const auto& [k, label] : keys) rows.push_back({label, num(at(*e, fmt::format("/{}", k)))});
    o += html::table({"term", "energy [J]"}, rows, "kv");
  }
  std::string figs;
  figs += d.figure(d.sim_dir + "position.png", "Position (step response)");
  figs += d.figure(d.sim_dir + "current.png", "Coil current");
  figs += d.figure(d.sim_dir + "control_effort.png", "Control effort");
  figs += d.figure(d.sim_dir + "temperature.png", "Coil temperature");
  o += figs.empty() ? html::not_available("step-response plots") : figs_block(figs);
  if (!d.rec_sim.is_null()) {
    o += fmt::format("<h3>Recommended design</h3>\n{}", metrics_table(d.rec_sim));
    o += d.figure("recommended/simulate/position.png", "Recommended design: position");
  }
  return o;
}

std::string discrepancies(Context&) {
  // docs/theory.md 5.3 and 6.7: the items that change a number vca prints (not the typos).
  return "<p>Where the paper contradicts itself, vca's choice (docs/theory.md sections 5.3 and 6.7):</p>\n<ul>\n"
         "<li>Eqs. (13), (14), (16) do not follow from (1)-(6) (c for d, c for c B_g, a missing factor l); vca "
         "uses the re-derived circuit (T5.13)-(T5.16).</li>\n"
         "<li>Eq. (4) puts B_g at the gap's mean radius, (6) at the pole radius: (4) overestimates the force by "
         "(r + g/2)/r (1.17 for Table 3). Kept as specified; the FEA measures the real force.</li>\n"
         "<li>Table 3 is not a point of the stated problem: (T5.4) needs B_g = 1.263 T for 15 N, (T5.5) gives "
         "7.2 T, (T5.6) gives 0.8125 T.</li>\n"
         "<li>The front is unbounded and Table 1 admits undefined designs (B_g = 0, J = 0, l = 0): a region of "
         "interest (T5.19a); the three objectives do not fix a design: a family rule (T5.32).</li>\n"
         "<li>Table 4: k_s/m = 120.16 s<sup>-2</sup> but G(s) has 103.18 s<sup>-2</sup>; k_s's unit printed as "
         "N.s/m; G(s)'s numerator is physical only in mm/V.</li>\n"
         "<li>The EMF (22) with a position-dependent L omits L'(x) v I (and (24) the reluctance force): not "
         "energy-consistent (T6.23); the energy balance above shows the defect.</li>\n"
         "<li>No sample time, no amplifier component values and no L(x) table are given: vca's choices are in "
         "the case file.</li>\n"
         "<li>The magnetisation direction: the case uses -z so that F and K are positive (README).</li>\n"
         "</ul>\n";
}

std::string provenance(Context& c) {
  Document& d = c.doc;
  const json* prov = at(d.run, "/provenance");
  const json empty = json::object();
  const json& p = prov && prov->is_object() ? *prov : empty;
  std::vector<std::vector<std::string>> rows = {
      {"report generated (UTC)", esc(c.generated_utc)},
      {"run started (UTC)", str(at(p, "/started_utc"))},
      {"vca version (run)", str(at(p, "/vca_version"))},
      {"git commit (run)", str(at(p, "/git_hash"))},
      {"case file SHA-256", c.case_sha256.empty() ? "n/a" : fmt::format("<code>{}</code>", c.case_sha256)},
      {"threads", str(first({{&p, "/threads"}, {&d.sweep, "/threads"}, {&d.verify, "/settings/threads"}}))},
      {"sweep mesh", d.sweep.is_null() ? "n/a"
                                       : fmt::format("{} triangles, {} nodes, P{}, {} unknowns",
                                                     num(at(d.sweep, "/mesh/triangles")), num(at(d.sweep, "/mesh/nodes")),
                                                     num(at(d.sweep, "/mesh/element_order")), num(at(d.sweep, "/mesh/dofs")))},
      {"Newton", d.sweep.is_null() ? "n/a"
                                   : fmt::format("residual tol {}, update tol {}, at most {} iterations, line search {}",
                                                 num(at(d.sweep, "/solver/residual_tol")),
                                                 num(at(d.sweep, "/solver/update_tol")),
                                                 num(at(d.sweep, "/solver/max_newton_iterations")),
                                                 num(at(d.sweep, "/solver/line_search")))},
      {"linear solver", str(at(d.sweep, "/solver/linear_solver"))},
      {"BLAS", str(at(d.sweep, "/solver/blas"))},
      {"post-processing", d.sweep.is_null() ? "n/a"
                                            : fmt::format("disc {} mm, lattice {} mm, stress band {} mm, knee {}",
                                                          num(at(d.sweep, "/postproc/disc_diameter_mm")),
                                                          num(at(d.sweep, "/postproc/sample_spacing_mm")),
                                                          num(at(d.sweep, "/postproc/stress_band_mm")),
                                                          str(at(d.sweep, "/postproc/B_knee_T")))},
      {"design seed", str(at(d.optimize, "/seed"))}};
  std::string o = html::table({}, rows, "kv");
  o += "<h3>Wall time per stage [s]</h3>\n";
  std::vector<std::vector<std::string>> times;
  for (const char* st : {"mesh", "solve", "render", "sweep", "simulate", "optimize", "verify", "verify_case"})
    if (const json* w = at(d.run, fmt::format("/{}/wall_s", st))) {
      times.push_back({st, num(w, 3)});
      if (const json* ww = at(d.run, fmt::format("/{}/worst/wall_s", st)))
        times.push_back({fmt::format("{} (worst position)", st), num(ww, 3)});
    }
  if (times.empty()) {
    for (const auto& [name, doc] : {std::pair<const char*, const json*>{"sweep", &d.sweep}, {"verify", &d.verify}})
      if (const json* w = at(*doc, "/wall_s")) times.push_back({name, num(w, 3)});
  }
  if (const json* w = at(d.run, "/wall_s")) times.push_back({"<strong>whole run</strong>", num(w, 3)});
  o += times.empty() ? html::not_available("stage wall times") : html::table({"stage", "wall [s]"}, times, "kv");
  o += "<p class=\"small\">The report's own build time is in run.json (report.wall_s); this file was built from: ";
  for (std::size_t i = 0; i < d.found().size(); ++i) o += fmt::format("{}{}", i ? ", " : "", esc(d.found()[i]));
  o += ".</p>\n";
  if (!d.notes().empty()) {
    o += "<p>Problems while reading:</p><ul>";
    for (const auto& n : d.notes()) o += fmt::format("<li>{}</li>", esc(n));
    o += "</ul>\n";
  }
  return o;
}

}  // namespace vca::report::section
