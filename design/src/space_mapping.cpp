// Space mapping of the analytic circuit (docs/theory.md 5.9, T5.41-T5.43).
#include <vca/design/space_mapping.hpp>

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include <vca/common/error.hpp>
#include <vca/common/log.hpp>
#include <vca/common/units.hpp>
#include <vca/design/candidate.hpp>
#include <vca/design/candidate_geometry.hpp>
#include <vca/design/optimize.hpp>
#include <vca/design/stator_sizing.hpp>

namespace vca::design {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// The measured factors of one verified design (T5.41): k_F = min_x F_dir / F_circuit, with the
// uncorrected circuit's force at the built geometry and current (analytic_prediction, T5.28).
void measure(const DesignSettings& s, SpaceMappingIteration& it) {
  const mesh::CvcaParams& p = it.candidate.geometry.cvca;
  it.q = p.l / p.g;
  it.F_circuit = analytic_prediction(s, p).forward.F;
  it.k_F_predicted = it.correction.force_factor(p.l, p.g);
  const auto& v = it.verdict;
  it.k_F_measured = v.status != "failed" && std::isfinite(v.F_min) && it.F_circuit > 0 ? v.F_min / it.F_circuit : nan;
  it.k_B_measured = std::isfinite(v.B_g_fea) && v.B_g_analytic > 0 ? v.B_g_fea / v.B_g_analytic : nan;
  it.V_iron = iron_volume(p);
}

}  // namespace

std::vector<CorrectionSample> correction_samples(const std::vector<SpaceMappingIteration>& its) {
  std::vector<CorrectionSample> out;
  for (const auto& it : its)
    if (std::isfinite(it.k_F_measured))
      out.push_back({it.candidate.geometry.cvca.l, it.candidate.geometry.cvca.g, it.k_F_measured, it.k_B_measured});
  return out;
}

FineModel fea_fine_model(const VerifyOptions& o) {
  return [o](const DesignSettings& s, const std::vector<VerifyCandidate>& c) { return verify_candidates(s, c, o); };
}

SpaceMappingResult run_space_mapping(const DesignSettings& s, const VerifyCandidate& start,
                                     const CandidateVerdict& start_verdict, const SpaceMappingOptions& o,
                                     const FineModel& fine) {
  if (o.max_iterations < 1 || o.max_iterations > 50)
    throw common::InputError(s.file, "refine.mapping_iterations", 0,
                             fmt::format("{} iterations: give 1..50 (each is an NSGA-II run and an FEA check)", o.max_iterations));
  if (!(o.force_margin >= 0 && o.force_margin < 1) || !(o.force_tolerance >= 0 && o.force_tolerance < 1) ||
      !(o.q_min >= 0 && o.q_min <= 10))
    throw common::InputError(s.file, "refine", 0,
                             "force_margin and force_tolerance must lie in [0, 1), l_over_g_min in [0, 10]");
  const double F_N = s.spec.F;
  const double F_ok = F_N * (1 - o.force_tolerance);
  SpaceMappingResult res;
  SpaceMappingIteration it0;
  it0.candidate = start;
  it0.verdict = start_verdict;
  measure(s, it0);
  res.iterations.push_back(std::move(it0));
  res.fea_evaluations = 1;
  auto passes_force = [&](const CandidateVerdict& v) { return v.status != "failed" && v.F_min >= F_ok; };
  if (passes_force(start_verdict)) {
    res.converged = true;
    res.reason = fmt::format("the start meets the force: F_min = {:.2f} N >= {:.4g} N", start_verdict.F_min, F_ok);
    return res;
  }
  for (std::size_t k = 1; k <= o.max_iterations; ++k) {
    const std::vector<CorrectionSample> samples = correction_samples(res.iterations);
    if (samples.empty()) {
      res.reason = "no verified design to fit the correction to (every FEA failed)";
      break;
    }
    res.correction = fit_correction(samples, o.q_min);
    DesignSettings sk = s;
    sk.correction = res.correction;
    sk.spec.F = F_N * (1 + o.force_margin);
    sk.family = FamilyRule::None;
    OptimizeResult opt;
    try {
      opt = run_optimize(sk);
    } catch (const common::SolverError& e) {
      res.reason = fmt::format("iteration {}: the corrected circuit has no feasible design ({})", k, e.what());
      break;
    }
    SpaceMappingIteration it;
    it.iteration = k;
    it.correction = res.correction;
    for (const auto& row : opt.front) it.front.push_back({row.design.r, row.design.g, row.design.r_m});
    CandidateTemplate tmpl = candidate_template(sk);
    if (sk.round_to_mm) tmpl.stator_grid = common::units::mm;
    it.candidate.index = k;
    it.candidate.label = fmt::format("refine {}", k);
    it.candidate.selected = true;
    it.candidate.geometry = candidate_geometry(sk, tmpl, opt.rounded.geo);
    it.note = opt.rounded.note;
    it.verdict = fine(s, {it.candidate}).front();
    ++res.fea_evaluations;
    measure(s, it);
    common::log::info("space mapping {}: k_F = {:.4f} + {:.4f} ln(l/g); l/g = {:.3f}, predicted {:.4f}, measured {:.4f}; "
                      "F_min = {:.2f} N", k, res.correction.a0, res.correction.a1, it.q, it.k_F_predicted,
                      it.k_F_measured, it.verdict.F_min);
    const bool ok = passes_force(it.verdict);
    res.iterations.push_back(std::move(it));
    if (ok) {
      res.converged = true;
      res.reason = fmt::format("iteration {}: F_min = {:.2f} N >= {:.4g} N over the stroke", k,
                               res.iterations.back().verdict.F_min, F_ok);
      break;
    }
  }
  if (!res.converged && res.reason.empty())
    res.reason = fmt::format("not converged in {} iterations: the best F_min is below {:.4g} N", o.max_iterations, F_ok);
  // The fit of all samples, the last included (reported).
  const auto samples = correction_samples(res.iterations);
  if (!samples.empty()) res.correction = fit_correction(samples, o.q_min);
  res.best = res.iterations.size() - 1;
  if (!res.converged) {
    double best_F = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < res.iterations.size(); ++i) {
      const double F = res.iterations[i].verdict.F_min;
      if (std::isfinite(F) && F > best_F) best_F = F, res.best = i;
    }
  }
  return res;
}

}  // namespace vca::design
