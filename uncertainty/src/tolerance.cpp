// Planning and analysis of a tolerance study (docs/theory.md 7, T7.1-T7.5).
#include <vca/uncertainty/tolerance.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include <fmt/format.h>

#include <vca/common/units.hpp>
#include <vca/mesh/mesh_bounds.hpp>
#include <vca/mesh/model.hpp>
#include <vca/uncertainty/latin_hypercube.hpp>
#include <vca/uncertainty/perturb.hpp>
#include <vca/uncertainty/statistics.hpp>

namespace vca::uncertainty {

namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
}  // namespace

// (T7.1) u = LHS(n, d, seed); deviation_k = F_k^-1(u_k); (T7.2) the built actuator of each sample.
ToleranceStudy plan_tolerance(const design::DesignSettings& s, const mesh::CvcaParams& nominal,
                              const std::map<std::string, mesh::MaterialSpec>& materials, const ToleranceSpec& spec,
                              const std::string& file) {
  check_tolerances(spec, nominal, materials, file);
  ToleranceStudy st;
  st.spec = spec;
  const std::size_t n = spec.samples, d = spec.tolerances.size();
  st.u = latin_hypercube(n, d, spec.seed);
  design::VerifyCandidate nom = design::case_candidates(s, nominal).front();
  nom.label = "nominal";
  nom.geometry.cvca.I = nominal.current();  // the same current as every sample (T7.2)
  nom.geometry.cvca.current_given = true;
  st.candidates.push_back(nom);
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<double> dev(d);
    for (std::size_t k = 0; k < d; ++k) dev[k] = spec.tolerances[k].deviation(st.u[i * d + k]);
    PerturbedDesign pd = perturb(nominal, materials, spec.tolerances, dev);
    design::VerifyCandidate c = nom;
    c.index = i + 1;
    c.label = fmt::format("sample {}", i + 1);
    c.geometry.cvca = pd.cvca;
    c.geometry.warnings.clear();
    for (const std::string& name : {nominal.magnet_material, nominal.core_material})
      if (pd.materials.at(name).Br != materials.at(name).Br || pd.materials.at(name).bh_B != materials.at(name).bh_B ||
          pd.materials.at(name).mu_r != materials.at(name).mu_r)
        c.materials[name] = pd.materials.at(name);
    st.candidates.push_back(std::move(c));
    st.deviations.push_back(std::move(dev));
  }
  return st;
}

double estimate_cpu_s(const mesh::CvcaParams& nominal, const ToleranceSpec& spec, const design::VerifyOptions& o) {
  const mesh::Model m = mesh::cvca_model(nominal, o.materials, o.mesh_controls, o.boundary, "nominal", o.source);
  const double triangles = mesh::estimate_mesh(m.problem_at(nominal.x, mesh::CoilModel::Band), 1e9).triangles;
  return static_cast<double>(spec.samples + 1) * static_cast<double>(spec.positions) * triangles *
         cpu_s_per_triangle_position;
}

const std::vector<OutputColumn>& output_columns() {
  using common::units::mH;
  static const std::vector<OutputColumn> c = {
      {"F_min_N", [](const design::CandidateVerdict& v) { return v.F_min; }},
      {"F_max_N", [](const design::CandidateVerdict& v) { return v.F_max; }},
      {"K_min_N_per_A", [](const design::CandidateVerdict& v) { return v.K_min; }},
      {"K_max_N_per_A", [](const design::CandidateVerdict& v) { return v.K_max; }},
      {"K_ripple_pct", [](const design::CandidateVerdict& v) { return v.K_ripple_pct; }},
      {"L_min_mH", [](const design::CandidateVerdict& v) { return v.L_min / mH; }},
      {"L_max_mH", [](const design::CandidateVerdict& v) { return v.L_max / mH; }},
      {"sat_fraction_max", [](const design::CandidateVerdict& v) { return v.sat_fraction_max; }},
      {"B_avg_max_iron_T", [](const design::CandidateVerdict& v) { return v.B_avg_max_iron; }},
      {"demag_margin", [](const design::CandidateVerdict& v) { return v.demag_margin; }},
      {"B_magnet_min_T", [](const design::CandidateVerdict& v) { return v.B_magnet_min; }},
  };
  return c;
}

const OutputStats& ToleranceAnalysis::output(const std::string& column) const {
  for (const auto& o : outputs)
    if (o.column == column) return o;
  throw std::out_of_range("ToleranceAnalysis::output: " + column);
}

// (T7.3) quantiles and moments, (T7.4) the yield and its Wilson interval, (T7.5) SRC, R^2,
// Spearman's rho and the tornado bars b_j (-t_j, +t_j), all over the verified samples.
ToleranceAnalysis analyse(const ToleranceStudy& study, const std::vector<design::CandidateVerdict>& verdicts) {
  ToleranceAnalysis a;
  const std::size_t n = study.deviations.size(), d = study.spec.tolerances.size();
  a.samples = n;
  for (std::size_t i = 1; i <= n; ++i) {
    const auto& v = verdicts.at(i);
    if (v.status != "failed") ++a.verified;
    if (v.pass) ++a.pass;
    for (const auto& r : v.reasons) ++a.fail_by_reason[r];
  }
  a.yield = n ? static_cast<double>(a.pass) / static_cast<double>(n) : nan;
  const Interval w = wilson_interval(a.pass, n);
  a.yield_lo = w.lo;
  a.yield_hi = w.hi;
  for (const OutputColumn& col : output_columns()) {
    OutputStats o;
    o.column = col.column;
    o.nominal = col.value(verdicts.at(0));
    std::vector<double> y, X;
    for (std::size_t i = 1; i <= n; ++i) {
      const double yi = col.value(verdicts[i]);
      if (verdicts[i].status == "failed" || !std::isfinite(yi)) continue;
      y.push_back(yi);
      X.insert(X.end(), study.deviations[i - 1].begin(), study.deviations[i - 1].end());
    }
    o.n = y.size();
    if (o.n > 0) {
      o.mean = std::accumulate(y.begin(), y.end(), 0.0) / static_cast<double>(o.n);
      double ss = 0;
      for (double v : y) ss += (v - o.mean) * (v - o.mean);
      o.std = o.n > 1 ? std::sqrt(ss / static_cast<double>(o.n - 1)) : 0;
    } else {
      o.mean = o.std = nan;
    }
    for (double q : quantile_levels) o.quantiles.push_back(quantile(y, q));
    const Regression r = regress(X, d, y);
    o.r2 = r.ok ? r.r2 : nan;
    o.b = r.b;
    o.src = r.src;
    for (std::size_t j = 0; j < d; ++j) {
      std::vector<double> xj(o.n);
      for (std::size_t i = 0; i < o.n; ++i) xj[i] = X[i * d + j];
      o.spearman.push_back(spearman(xj, y));
      const double t = study.spec.tolerances[j].plus_minus;
      o.low.push_back(-r.b[j] * t);
      o.high.push_back(r.b[j] * t);
    }
    if (r.ok) {
      o.ranking.resize(d);
      std::iota(o.ranking.begin(), o.ranking.end(), std::size_t{0});
      std::stable_sort(o.ranking.begin(), o.ranking.end(),
                       [&](std::size_t p, std::size_t q) { return std::abs(o.src[p]) > std::abs(o.src[q]); });
    } else {
      for (auto* v : {&o.b, &o.src, &o.low, &o.high}) std::fill(v->begin(), v->end(), nan);
    }
    a.outputs.push_back(std::move(o));
  }
  return a;
}

}  // namespace vca::uncertainty
