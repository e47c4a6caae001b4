// `vca refine` (issue 17): screening, space mapping, stator sizing, final verification
// (docs/theory.md 5.9); refine.json and its plots.
#include <vca/design/refine.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <vca/common/error.hpp>
#include <vca/common/log.hpp>
#include <vca/common/units.hpp>
#include <vca/design/candidate_geometry.hpp>
#include <vca/design/optimize.hpp>
#include <vca/plot/chart.hpp>
#include <vca/raster/png.hpp>

#include "figure_png.hpp"

namespace vca::design {

namespace {

constexpr double mm = common::units::mm;
constexpr double mm3 = common::units::mm3;
constexpr double Apmm2 = common::units::A_per_mm2;
using json = nlohmann::ordered_json;

json num(double v) { return std::isfinite(v) ? json(v) : json(); }

json correction_json(const ModelCorrection& c) {
  return {{"form", "k_F = a0 + a1 ln(l/g), k_B = b0 + b1 ln(l/g) (T5.41)"},
          {"a0", c.a0}, {"a1", c.a1}, {"b0", c.b0}, {"b1", c.b1}, {"l_over_g_min", c.q_min}, {"l_m_over_s_min", c.m_min}};
}

// One design of the history: its [cvca] variables, stator, the FEA verdict's numbers, P, V_iron.
json design_json(const VerifyCandidate& c, const CandidateVerdict& v, double t) {
  const auto& p = c.geometry.cvca;
  json j = json::parse(candidate_json_text(c, v));
  j["F_max_N"] = num(v.F_max);
  j["saturated"] = std::find(v.reasons.begin(), v.reasons.end(), "saturated") != v.reasons.end();
  j["sat_margin"] = num(v.status == "failed" ? std::numeric_limits<double>::quiet_NaN() : t - v.sat_fraction_max);
  j["P_W"] = num(v.P_fea);
  j["iron_volume_mm3"] = iron_volume(p) / mm3;
  j["R_A_mm"] = p.R_A() / mm;
  j["l_over_g"] = p.l / p.g;
  return j;
}

}  // namespace

RefineResult run_refine(const DesignSettings& s, const VerifyCandidate& start, const RefineOptions& o,
                        VerifyOptions screening, const VerifyOptions& final_verify) {
  const auto t0 = std::chrono::steady_clock::now();
  if (o.screening_positions < 2 || o.screening_positions > 200)
    throw common::InputError(s.file, "refine.screening_positions", 0,
                             fmt::format("{} positions: give 2..200", o.screening_positions));
  screening.positions = o.screening_positions;
  screening.keep_sweeps = false;
  RefineResult r;
  r.sat_threshold = screening.post.sat_threshold;
  r.start = start;
  r.start_verdict = verify_candidates(s, {start}, screening).front();
  ++r.fea_evaluations;
  VerifyCandidate design = start;
  const bool force_missed = r.start_verdict.status == "failed" || !(r.start_verdict.F_min >= s.spec.F);
  if (o.space_mapping && force_missed) {
    r.mapping = run_space_mapping(s, start, r.start_verdict, o.mapping, fea_fine_model(screening));
    r.fea_evaluations += r.mapping->fea_evaluations - 1;  // the start is counted above
    try {
      for (const auto& row : run_optimize(s).front) r.front_uncorrected.push_back({row.design.r, row.design.g, row.design.r_m});
    } catch (const common::SolverError& e) {
      common::log::warn("refine: the uncorrected front for the plot: {}", e.what());
    }
    design = r.mapping->iterations[r.mapping->best].candidate;
  }
  if (o.stator_sizing) {
    StatorSizingOptions so = o.stator;
    so.screening = screening;
    r.stator = size_stator_by_fea(s, design, so);
    r.fea_evaluations += r.stator->fea_evaluations;
    if (r.stator->feasible) design = r.stator->best;
  }
  design.label = "refined";
  r.final_candidate = design;
  r.final_verdict = verify_candidates(s, {design}, final_verify).front();
  ++r.fea_evaluations;
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

std::string refine_json_text(const RefineResult& r, const RefineOptions& o, const std::string& case_name,
                             const std::string& candidate_spec) {
  json j;
  j["case"] = case_name;
  j["candidate"] = candidate_spec;
  j["settings"] = {{"space_mapping", o.space_mapping},
                   {"stator_sizing", o.stator_sizing},
                   {"screening_positions", o.screening_positions},
                   {"mapping_iterations", o.mapping.max_iterations},
                   {"force_margin", o.mapping.force_margin},
                   {"force_tolerance", o.mapping.force_tolerance},
                   {"l_over_g_min", o.mapping.q_min},
                   {"l_m_over_s_min", o.mapping.m_min},
                   {"reversal_raise", o.mapping.reversal_raise},
                   {"stator_evaluations", o.stator.max_evaluations},
                   {"saturation_margin", o.stator.saturation_margin},
                   {"min_thickness_mm", o.stator.min_thickness / mm},
                   {"max_thickness_mm", o.stator.max_thickness / mm},
                   {"R_A_max_mm", o.stator.R_A_max / mm},
                   {"method", "stator: NLopt COBYLA on the FEA screening (T5.40); circuit: space mapping k_F(l/g) (T5.41-T5.43)"}};
  // history: the start, each space-mapping iteration, the sized stator, the final verification.
  json hist = json::array();
  auto entry = [&](const char* phase, std::size_t it, const ModelCorrection* c, const VerifyCandidate& cand,
                   const CandidateVerdict& v) {
    json e;
    e["phase"] = phase;
    e["iteration"] = it;
    e["correction"] = c ? correction_json(*c) : json();
    e["design"] = design_json(cand, v, r.sat_threshold);
    e["F_min_N"] = num(v.F_min);
    e["verdict"] = v.pass ? "PASS" : "FAIL";
    e["reasons"] = v.reasons;
    e["sat_fraction_max"] = num(v.sat_fraction_max);
    e["P_W"] = num(v.P_fea);
    e["iron_volume_mm3"] = iron_volume(cand.geometry.cvca) / mm3;
    hist.push_back(e);
  };
  entry("start", 0, nullptr, r.start, r.start_verdict);
  if (r.mapping) {
    json its = json::array();
    for (const auto& it : r.mapping->iterations) {
      if (it.iteration > 0) entry(it.route == "redesign" ? "space_mapping_redesign" : "space_mapping_current",
                                  it.iteration, &it.correction, it.candidate, it.verdict);
      its.push_back({{"iteration", it.iteration},
                     {"route", it.route},
                     {"correction", correction_json(it.correction)},
                     {"l_over_g", it.q},
                     {"k_F_predicted", it.k_F_predicted},
                     {"k_F_measured", num(it.k_F_measured)},
                     {"k_B_measured", num(it.k_B_measured)},
                     {"F_circuit_N", it.F_circuit},
                     {"F_min_N", num(it.verdict.F_min)},
                     {"J_A_per_mm2", it.candidate.geometry.cvca.J / Apmm2},
                     {"P_W", num(it.verdict.P_fea)},
                     {"iron_volume_mm3", it.V_iron / mm3},
                     {"front_points", it.front.size()},
                     {"note", it.note}});
    }
    j["space_mapping"] = {{"converged", r.mapping->converged},
                          {"redesign_converged", r.mapping->redesign_converged},
                          {"reason", r.mapping->reason},
                          {"fea_evaluations", r.mapping->fea_evaluations},
                          {"chosen", r.mapping->best},
                          {"chosen_route", r.mapping->iterations[r.mapping->best].route},
                          {"last_redesign_failure", r.mapping->last_redesign_failure},
                          {"correction", correction_json(r.mapping->correction)},
                          {"iterations", its}};
  } else {
    j["space_mapping"] = json();
  }
  if (r.stator) {
    const auto& st = *r.stator;
    json ev = json::array();
    for (const auto& e : st.history)
      ev.push_back({{"evaluation", e.evaluation}, {"x1_mm", e.x1 / mm}, {"x2_mm", e.x2 / mm}, {"x3_mm", e.x3 / mm},
                    {"iron_volume_mm3", e.V_iron / mm3}, {"sat_fraction", num(e.sat_fraction)},
                    {"sat_region", e.sat_region}, {"sat_margin", num(e.sat_margin)}, {"F_min_N", num(e.F_min)},
                    {"c_sat", e.c_sat}, {"c_F", e.c_F}, {"feasible", e.feasible}, {"status", e.status}});
    j["stator_sizing"] = {{"feasible", st.feasible},
                          {"iterations", st.iterations},
                          {"fea_evaluations", st.fea_evaluations},
                          {"stop_reason", st.stop_reason},
                          {"F_floor_N", st.F_floor},
                          {"iron_volume_start_mm3", st.V_start / mm3},
                          {"iron_volume_mm3", st.V_best / mm3},
                          {"start", design_json(st.start, st.start_verdict, r.sat_threshold)},
                          {"best", design_json(st.best, st.best_verdict, r.sat_threshold)},
                          {"constraint_history", ev}};
    entry("stator_sizing", st.iterations, nullptr, st.best, st.best_verdict);
  } else {
    j["stator_sizing"] = json();
  }
  entry("final", 0, r.mapping ? &r.mapping->correction : nullptr, r.final_candidate, r.final_verdict);
  j["history"] = hist;
  j["final"] = design_json(r.final_candidate, r.final_verdict, r.sat_threshold);
  j["verdict"] = r.final_verdict.pass ? "PASS" : "FAIL";
  j["fea_evaluations"] = r.fea_evaluations;
  j["wall_s"] = r.wall_s;
  return j.dump(2) + "\n";
}

std::vector<unsigned char> refine_history_png(const RefineResult& r, const DesignSettings& s, const RefineOptions& o) {
  using plot::Color;
  using plot::Series;
  using plot::Style;
  plot::Figure fig;
  fig.width = 1500;
  fig.height = 560;
  {
    plot::Panel p;
    p.title = "Space mapping: FEA force over the stroke";
    p.xlabel = "iteration";
    p.ylabel = "F_min [N]";
    Series start{"start (FEA)", {0.0}, {r.start_verdict.F_min}, Color{60, 60, 60}, 6, Style::Disc};
    Series redesign{"redesign: NSGA-II on the corrected circuit (FEA)", {}, {}, Color{31, 119, 180}, 6, Style::Disc};
    Series current{"start geometry, J re-solved (FEA)", {}, {}, Color{44, 160, 44}, 6, Style::Square};
    Series pred{"predicted by the corrected circuit", {}, {}, Color{255, 127, 14}, 6, Style::Cross};
    Series fea_pts = start;  // the x extent
    if (r.mapping)
      for (const auto& it : r.mapping->iterations) {
        if (it.iteration == 0) continue;
        const double k = static_cast<double>(it.iteration);
        (it.route == "redesign" ? redesign : current).x.push_back(k);
        (it.route == "redesign" ? redesign : current).y.push_back(it.verdict.F_min);
        pred.x.push_back(k), pred.y.push_back(it.k_F_predicted * it.F_circuit);
        fea_pts.x.push_back(k);
      }
    const double x_hi = std::max(1.0, fea_pts.x.empty() ? 1.0 : fea_pts.x.back());
    Series req{"requirement F_N", {0.0, x_hi}, {s.spec.F, s.spec.F}, Color{214, 39, 40}, 1.5, Style::Dashed};
    p.series = {req, start, redesign, current, pred};
    p.legend = plot::LegendPlace::TopLeft;
    p.y_margin = 0.6;  // room above the data for the legend
    fig.panels.push_back(p);
  }
  Series vol{"iron volume", {}, {}, Color{44, 160, 44}, 2, Style::Line};
  Series feas{"feasible", {}, {}, Color{44, 160, 44}, 5, Style::Disc};
  Series infeas{"infeasible", {}, {}, Color{214, 39, 40}, 5, Style::Cross};
  Series sat{"max region fraction above the knee", {}, {}, Color{148, 103, 189}, 2, Style::Line};
  if (r.stator)
    for (const auto& e : r.stator->history) {
      const double k = static_cast<double>(e.evaluation);
      vol.x.push_back(k), vol.y.push_back(e.V_iron / (1000 * mm3));
      (e.feasible ? feas : infeas).x.push_back(k);
      (e.feasible ? feas : infeas).y.push_back(e.V_iron / (1000 * mm3));
      sat.x.push_back(k), sat.y.push_back(100 * e.sat_fraction);
    }
  {
    plot::Panel p;
    p.title = "Stator sizing (COBYLA): iron volume";
    p.xlabel = "FEA evaluation";
    p.ylabel = "iron volume [cm^3]";
    p.series = {vol, feas, infeas};
    if (vol.x.empty()) p.series = {Series{"(not run)", {0.0, 1.0}, {0.0, 0.0}, Color{160, 160, 160}, 1, Style::Line}};
    fig.panels.push_back(p);
  }
  {
    plot::Panel p;
    p.title = "Stator sizing: saturation constraint";
    p.xlabel = "FEA evaluation";
    p.ylabel = "volume fraction above the knee [%]";
    const double t = 100 * r.sat_threshold;
    const double x_hi = std::max(1.0, vol.x.empty() ? 1.0 : vol.x.back());
    Series thr{"threshold t", {1.0, x_hi}, {t, t}, Color{214, 39, 40}, 1.5, Style::Dashed};
    Series lim{"t - margin", {1.0, x_hi}, {t - 100 * o.stator.saturation_margin, t - 100 * o.stator.saturation_margin},
               Color{255, 127, 14}, 1.5, Style::Dashed};
    p.series = {thr, lim, sat};
    fig.panels.push_back(p);
  }
  return detail::figure_png(fig, "refine_history.png");
}

std::vector<unsigned char> refine_front_png(const RefineResult& r) {
  using plot::Color;
  using plot::Series;
  using plot::Style;
  Series unc{"front, uncorrected circuit", {}, {}, Color{160, 160, 160}, 2, Style::Dots};
  for (const auto& f : r.front_uncorrected) unc.x.push_back(f[1] / mm), unc.y.push_back(f[0] / mm);
  Series cor{"front, corrected circuit (last iteration)", {}, {}, Color{31, 119, 180}, 2, Style::Dots};
  Series designs{"designs of the iterations", {}, {}, Color{255, 127, 14}, 5, Style::Square};
  if (r.mapping) {
    for (const auto& f : r.mapping->iterations.back().front) cor.x.push_back(f[1] / mm), cor.y.push_back(f[0] / mm);
    for (const auto& it : r.mapping->iterations)
      designs.x.push_back(it.candidate.geometry.cvca.g / mm), designs.y.push_back(it.candidate.geometry.cvca.r / mm);
  }
  Series fin{"final design", {r.final_candidate.geometry.cvca.g / mm}, {r.final_candidate.geometry.cvca.r / mm},
             r.final_verdict.pass ? Color{44, 160, 44} : Color{214, 39, 40}, 8, Style::Cross};
  plot::Panel p;
  p.title = "Corrected vs uncorrected front: core radius over air gap";
  p.xlabel = "air gap g [mm]";
  p.ylabel = "core radius r [mm]";
  p.series = {unc, cor, designs, fin};
  plot::Figure fig;
  fig.panels = {p};
  fig.width = 1000;
  fig.height = 640;
  return detail::figure_png(fig, "refine_front.png");
}

}  // namespace vca::design
