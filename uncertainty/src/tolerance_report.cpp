// Outputs of `vca tolerance`: tolerance.csv, tolerance.json (column and key names are a
// contract: issue 18; docs/case-format.md "vca tolerance").
#include <vca/uncertainty/tolerance.hpp>

#include <cmath>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <vca/common/units.hpp>

namespace vca::uncertainty {

namespace {

std::string num(double v) { return std::isfinite(v) ? fmt::format("{:.10g}", v) : "nan"; }
nlohmann::ordered_json jnum(double v) { return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(); }
/// A CSV text field: quoted, inner quotes doubled, line breaks flattened.
std::string field(const std::string& s) {
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
  return q + "\"";
}

const char* distribution_name(Distribution d) { return d == Distribution::Uniform ? "uniform" : "normal"; }

}  // namespace

std::string tolerance_csv_text(const ToleranceStudy& study, const std::vector<design::CandidateVerdict>& verdicts) {
  std::ostringstream os;
  os << "sample";
  for (const Tolerance& t : study.spec.tolerances) os << ',' << t.column();
  os << ",I_A";
  for (const OutputColumn& c : output_columns()) os << ',' << c.column;
  os << ",sat_region,verdict,reasons,status,reason,wall_s\n";
  for (std::size_t i = 0; i < study.candidates.size(); ++i) {
    const auto& v = verdicts.at(i);
    os << i;
    for (std::size_t k = 0; k < study.spec.tolerances.size(); ++k)
      os << ',' << num(i == 0 ? 0.0 : study.spec.tolerances[k].to_case_units(study.deviations[i - 1][k]));
    os << ',' << num(study.candidates[i].geometry.cvca.current());
    for (const OutputColumn& c : output_columns()) os << ',' << num(c.value(v));
    std::string reasons;
    for (std::size_t r = 0; r < v.reasons.size(); ++r) reasons += (r ? ";" : "") + v.reasons[r];
    os << ',' << field(v.sat_region) << ',' << (v.pass ? "PASS" : "FAIL") << ',' << field(reasons) << ',' << v.status
       << ',' << field(v.failure) << ',' << num(v.wall_s) << '\n';
  }
  return os.str();
}

// The sensitivity measure is stated in the file: SRC of a least-squares linear fit (T7.5), its
// R^2 (how much of the variance the linear model explains: SRC ranks are trustworthy when R^2
// is near 1), Spearman's rho beside it for monotone non-linear responses.
std::string tolerance_json_text(const ToleranceSummaryInput& in) {
  const ToleranceStudy& st = *in.study;
  const ToleranceAnalysis& a = *in.analysis;
  const auto& tol = st.spec.tolerances;
  nlohmann::ordered_json j;
  j["case"] = in.case_name;
  j["settings"] = {{"samples", st.spec.samples},
                   {"seed", st.spec.seed},
                   {"sampling", "latin_hypercube"},
                   {"positions", st.spec.positions},
                   {"F_required_N", in.options->F_required},
                   {"P_max_W", in.options->P_max},
                   {"I_A", st.candidates.front().geometry.cvca.current()},
                   {"threads", in.threads},
                   {"estimated_cpu_s", in.estimated_cpu_s}};
  nlohmann::ordered_json tj = nlohmann::ordered_json::array();
  for (const Tolerance& t : tol) {
    const ParameterInfo& i = info(t.parameter);
    nlohmann::ordered_json e = {{"name", i.name}, {"what", i.what}, {"distribution", distribution_name(t.distribution)}};
    e[i.relative ? "plus_minus_pct" : "plus_minus_mm"] = t.to_case_units(t.plus_minus);
    if (t.distribution == Distribution::Normal) e["sigmas"] = t.sigmas;
    e["column"] = t.column();
    tj.push_back(e);
  }
  j["tolerances"] = tj;
  const auto& nv = in.verdicts->front();
  nlohmann::ordered_json nom = {{"verdict", nv.pass ? "PASS" : "FAIL"}, {"reasons", nv.reasons}, {"status", nv.status}};
  for (const OutputColumn& c : output_columns()) nom[c.column] = jnum(c.value(nv));
  j["nominal"] = nom;
  nlohmann::ordered_json fails = nlohmann::ordered_json::object();
  for (const char* r : {"force_below_requirement", "force_reversal", "saturated", "demagnetised", "power_above_limit",
                        "solver_failed"})
    fails[r] = a.fail_by_reason.count(r) ? a.fail_by_reason.at(r) : 0;
  j["counts"] = {{"samples", a.samples}, {"verified", a.verified}, {"pass", a.pass},
                 {"fail", a.samples - a.pass}, {"failed", a.samples - a.verified}, {"fail_by_reason", fails}};
  j["yield"] = jnum(a.yield);
  j["yield_ci95"] = {jnum(a.yield_lo), jnum(a.yield_hi)};
  j["yield_rule"] = "share of the samples that PASS the verify verdict; a sample that could not be solved does not "
                    "pass; interval: Wilson score, 95 %";
  nlohmann::ordered_json qj = nlohmann::ordered_json::object();
  for (const OutputStats& o : a.outputs) {
    nlohmann::ordered_json e = {{"n", o.n}, {"nominal", jnum(o.nominal)}, {"mean", jnum(o.mean)}, {"std", jnum(o.std)}};
    for (std::size_t q = 0; q < std::size(quantile_levels); ++q)
      e[fmt::format("p{:g}", 100 * quantile_levels[q])] = jnum(o.quantiles[q]);
    qj[o.column] = e;
  }
  j["quantile_method"] = "Hyndman-Fan type 7 (linear between order statistics) over the verified samples";
  j["quantiles"] = qj;
  nlohmann::ordered_json sj = nlohmann::ordered_json::object();
  for (const OutputStats& o : a.outputs) {
    nlohmann::ordered_json ps = nlohmann::ordered_json::array();
    std::vector<std::size_t> order = o.ranking;
    for (std::size_t k = 0; order.empty() && k < tol.size(); ++k) order.push_back(k);  // no fit: case order
    for (std::size_t k : order)
      ps.push_back({{"name", info(tol[k].parameter).name},
                    {"src", jnum(o.src[k])},
                    {"spearman", jnum(o.spearman[k])},
                    {"change_at_minus_t", jnum(o.low[k])},
                    {"change_at_plus_t", jnum(o.high[k])}});
    sj[o.column] = {{"r2", jnum(o.r2)}, {"parameters", ps}};
  }
  j["sensitivity"] = {{"measure", "standardized regression coefficients (SRC = b_j s(x_j) / s(y) of a least-squares "
                                  "linear fit over the verified samples; ranked by |SRC|; r2 says how much of the "
                                  "variance the linear fit explains); Spearman rank correlation beside it; "
                                  "change_at_minus_t / change_at_plus_t = b_j (-t_j, +t_j), the tornado bars"},
                      {"outputs", sj}};
  nlohmann::ordered_json most = nlohmann::ordered_json::array();
  const OutputStats& F = a.output("F_min_N");
  for (std::size_t k : F.ranking) most.push_back(info(tol[k].parameter).name);
  j["most_influential"] = {{"output", "F_min_N"}, {"by", "|SRC|"}, {"parameters", most}};
  if (F.ranking.empty())
    j["most_influential"]["note"] = fmt::format("the linear fit needs at least {} verified samples (tolerances + 2)",
                                                tol.size() + 2);
  j["wall_s"] = in.wall_s;
  return j.dump(2) + "\n";
}

}  // namespace vca::uncertainty
