// Outputs of `vca verify`: verification.csv, verify.json, verified_front.png (column and key
// names are a contract: issue 12).
#include <vca/design/verify.hpp>

#include <vca/common/log.hpp>
#include <vca/common/units.hpp>
#include <vca/plot/chart.hpp>
#include <vca/raster/png.hpp>

#include <cmath>
#include <map>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "figure_png.hpp"

namespace vca::design {

namespace {

using common::units::mm;
constexpr double Apmm2 = common::units::A_per_mm2;

std::string num(double v) { return std::isfinite(v) ? fmt::format("{:.10g}", v) : "nan"; }
nlohmann::ordered_json jnum(double v) { return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(); }
std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}
std::string join(const std::vector<std::string>& v, const char* sep) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? sep : "") + v[i];
  return s;
}

}  // namespace

std::string verification_csv_text(const std::vector<VerifyCandidate>& cands, const std::vector<CandidateVerdict>& vs) {
  std::ostringstream os;
  os << "index,selected,B_g_T,J_A_per_mm2,l_m_mm,l_mm,r_mm,g_mm,r_m_mm,F_N,P_W,x1_mm,x2_mm,x3_mm,I_A,"
        "verdict,reasons,F_min_N,F_max_N,x_F_min_mm,K_min_N_per_A,K_max_N_per_A,K_ripple_pct,F_reluctance_max_N,"
        "sat_fraction_max,sat_region,sat_x_mm,B_avg_max_iron_T,B_magnet_min_T,demag_margin,P_fea_W,"
        "F_fea_over_analytic,B_g_fea_T,B_g_analytic_T,F_analytic_N,L_min_mH,L_max_mH,newton_iterations,status,"
        "wall_s\n";
  for (std::size_t k = 0; k < cands.size(); ++k) {
    const auto& c = cands[k];
    const auto& v = vs[k];
    const auto& p = c.geometry.cvca;
    const double B_g = c.pareto ? c.pareto->B_g : v.B_g_analytic;
    const double F = c.pareto ? c.pareto->F : v.F_analytic;
    const double P = c.pareto ? c.pareto->P : v.P_fea;
    os << c.index << ',' << (c.selected ? 1 : 0) << ',' << num(B_g) << ',' << num(p.J / Apmm2) << ','
       << num(p.l_m / mm) << ',' << num(p.l / mm) << ',' << num(p.r / mm) << ',' << num(p.g / mm) << ','
       << num(p.r_m / mm) << ',' << num(F) << ',' << num(P) << ',' << num(p.x1 / mm) << ',' << num(p.x2 / mm) << ','
       << num(p.x3 / mm) << ',' << num(v.I) << ',' << (v.pass ? "PASS" : "FAIL") << ','
       << quoted(join(v.reasons, ";")) << ',' << num(v.F_min) << ',' << num(v.F_max) << ',' << num(v.x_F_min / mm)
       << ',' << num(v.K_min) << ',' << num(v.K_max) << ',' << num(v.K_ripple_pct) << ',' << num(v.F_reluctance_max)
       << ',' << num(v.sat_fraction_max) << ',' << quoted(v.sat_region) << ',' << num(v.sat_x / mm) << ','
       << num(v.B_avg_max_iron) << ',' << num(v.B_magnet_min) << ',' << num(v.demag_margin) << ',' << num(v.P_fea)
       << ',' << num(v.F_fea_over_analytic) << ',' << num(v.B_g_fea) << ',' << num(v.B_g_analytic) << ','
       << num(v.F_analytic) << ',' << num(v.L_min / common::units::mH) << ',' << num(v.L_max / common::units::mH) << ','
       << v.newton_iterations << ',' << v.status << ',' << num(v.wall_s) << '\n';
  }
  return os.str();
}

std::string candidate_json_text(const VerifyCandidate& c, const CandidateVerdict& v) {
  const auto& p = c.geometry.cvca;
  nlohmann::ordered_json j;
  j["index"] = c.index;
  j["label"] = c.label;
  j["verdict"] = v.pass ? "PASS" : "FAIL";
  j["reasons"] = v.reasons;
  j["details"] = v.details;
  j["geometry_mm"] = {{"r", p.r / mm},   {"g", p.g / mm},   {"r_m", p.r_m / mm}, {"l_m", p.l_m / mm},
                      {"l", p.l / mm},   {"x1", p.x1 / mm}, {"x2", p.x2 / mm},   {"x3", p.x3 / mm}};
  j["J_A_per_mm2"] = p.J / Apmm2;
  j["I_A"] = v.I;
  j["F_min_N"] = jnum(v.F_min);
  j["F_fea_over_analytic"] = jnum(v.F_fea_over_analytic);
  j["sat_fraction_max"] = jnum(v.sat_fraction_max);
  j["sat_region"] = v.sat_region;
  j["status"] = v.status;
  j["warnings"] = c.geometry.warnings;
  return j.dump();
}

std::string verify_json_text(const VerifySummaryInput& in) {
  const auto& cands = *in.candidates;
  const auto& vs = *in.verdicts;
  nlohmann::ordered_json j;
  j["case"] = in.case_name;
  j["pareto"] = in.pareto_file;
  j["rows"] = in.rows_spec;
  j["settings"] = {{"positions", in.options->positions},
                   {"currents_A", in.options->currents},
                   {"F_required_N", in.options->F_required},
                   {"P_max_W", in.options->P_max},
                   {"sat_threshold", in.options->post.sat_threshold},
                   {"threads", in.threads}};
  std::size_t verified = 0, pass = 0, failed = 0;
  std::map<std::string, std::size_t> by_reason;
  for (const auto& v : vs) {
    if (v.status == "failed") ++failed;
    else ++verified;
    if (v.pass) ++pass;
    for (const auto& r : v.reasons) ++by_reason[r];
  }
  nlohmann::ordered_json fails = nlohmann::ordered_json::object();
  for (const char* r : {"force_below_requirement", "force_reversal", "saturated", "demagnetised", "power_above_limit",
                        "solver_failed"})
    fails[r] = by_reason[r];
  j["counts"] = {{"candidates", cands.size()}, {"verified", verified}, {"pass", pass}, {"fail", cands.size() - pass},
                 {"fail_by_reason", fails}, {"failed", failed}};
  auto cand_json = [&](std::size_t k) { return nlohmann::ordered_json::parse(candidate_json_text(cands[k], vs[k])); };
  j["best_passing"] = in.recommended ? cand_json(*in.recommended) : nlohmann::ordered_json();
  if (!in.recommended && in.closest) j["closest_to_passing"] = cand_json(*in.closest);
  nlohmann::ordered_json all = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < cands.size(); ++k) all.push_back(cand_json(k));
  j["candidates"] = all;
  j["recommendation_rule"] =
      "the knee of the passing candidates by the case's selection rule (T5.31 on the passing set, T5.38)";
  j["wall_s"] = in.wall_s;
  return j.dump(2) + "\n";
}

// The front (r over g, r_m over r, as pareto.png) with every verified candidate coloured by its
// verdict and marked by its first failure reason.
std::vector<unsigned char> verified_front_png(const std::vector<ParetoCsvRow>& front,
                                              const std::vector<VerifyCandidate>& cands,
                                              const std::vector<CandidateVerdict>& vs) {
  using plot::Color;
  using plot::Series;
  using plot::Style;
  Series pts{fmt::format("front ({} designs)", front.size()), {}, {}, Color{170, 190, 210}, 2.0, Style::Dots};
  Series pts2 = pts;
  pts2.name = "";
  for (const auto& r : front) {
    pts.x.push_back(r.g / mm);
    pts.y.push_back(r.r / mm);
    pts2.x.push_back(r.r / mm);
    pts2.y.push_back(r.r_m / mm);
  }
  struct Kind {
    const char* code;
    const char* name;
    Color color;
    Style style;
  };
  const Kind kinds[] = {{"pass", "PASS", Color{44, 160, 44}, Style::Disc},
                        {"force_below_requirement", "FAIL: force below requirement", Color{255, 127, 14}, Style::Square},
                        {"force_reversal", "FAIL: force reversal", Color{214, 39, 40}, Style::Cross},
                        {"saturated", "FAIL: saturated", Color{148, 103, 189}, Style::Square},
                        {"demagnetised", "FAIL: demagnetised", Color{140, 86, 75}, Style::Cross},
                        {"power_above_limit", "FAIL: power", Color{227, 119, 194}, Style::Square},
                        {"solver_failed", "FAIL: solver", Color{60, 60, 60}, Style::Cross}};
  std::vector<Series> s1, s2;
  for (const Kind& kd : kinds) {
    Series a{kd.name, {}, {}, kd.color, 5, kd.style}, b{"", {}, {}, kd.color, 5, kd.style};
    for (std::size_t k = 0; k < cands.size(); ++k) {
      const std::string first = vs[k].pass ? "pass" : vs[k].reasons.front();
      if (first != kd.code) continue;
      const auto& p = cands[k].geometry.cvca;
      a.x.push_back(p.g / mm);
      a.y.push_back(p.r / mm);
      b.x.push_back(p.r / mm);
      b.y.push_back(p.r_m / mm);
    }
    if (!a.x.empty()) s1.push_back(a), s2.push_back(b);
  }
  Series sel{"selected (optimiser)", {}, {}, Color{0, 0, 0}, 8, Style::Cross}, sel2 = sel;
  sel2.name = "";
  for (std::size_t k = 0; k < cands.size(); ++k)
    if (cands[k].selected) {
      const auto& p = cands[k].geometry.cvca;
      sel.x.push_back(p.g / mm), sel.y.push_back(p.r / mm);
      sel2.x.push_back(p.r / mm), sel2.y.push_back(p.r_m / mm);
    }
  plot::Panel p1;
  p1.title = "Verified candidates: core radius over air gap";
  p1.xlabel = "air gap g [mm]";
  p1.ylabel = "core radius r [mm]";
  p1.series = {pts};
  for (auto& s : s1) p1.series.push_back(s);
  if (!sel.x.empty()) p1.series.push_back(sel);
  plot::Panel p2;
  p2.title = "Verified candidates: magnet radius over core radius";
  p2.xlabel = "core radius r [mm]";
  p2.ylabel = "magnet radius r_m [mm]";
  p2.series = {pts2};
  for (auto& s : s2) p2.series.push_back(s);
  if (!sel2.x.empty()) p2.series.push_back(sel2);
  plot::Figure fig;
  fig.panels = {p1, p2};
  fig.width = 1400;
  fig.height = 620;
  return detail::figure_png(fig, "verified_front.png");
}

}  // namespace vca::design
