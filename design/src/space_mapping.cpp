// Space mapping of the analytic circuit (docs/theory.md 5.9, T5.41-T5.43).
#include <vca/design/space_mapping.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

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
    if (std::isfinite(it.k_F_measured) && it.k_F_measured > 0)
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
      !(o.q_min >= 0 && o.q_min <= 10) || !(o.m_min >= 0 && o.m_min <= 1) ||
      !(o.reversal_raise >= 1 && o.reversal_raise <= 10))
    throw common::InputError(s.file, "refine", 0,
                             "force_margin and force_tolerance must lie in [0, 1), l_over_g_min in [0, 10], l_m_over_s_min in "
                             "[0, 1], reversal_raise in [1, 10]");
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
  // Accepted: the force met and nothing else failing but saturation (the stator sizing's job):
  // a design over P_max, demagnetised or with a failed position is no answer.
  auto accepted = [&](const CandidateVerdict& v) {
    return passes_force(v) && v.status == "ok" &&
           std::all_of(v.reasons.begin(), v.reasons.end(), [](const std::string& r) {
             return r == "saturated" || r == "force_below_requirement";  // the latter within force_tolerance
           });
  };
  if (passes_force(start_verdict)) {
    res.converged = true;
    res.reason = fmt::format("the start meets the force: F_min = {:.2f} N >= {:.4g} N", start_verdict.F_min, F_ok);
    return res;
  }
  // (T5.43) The validity bound, raised above every design whose force reversed.
  const double q_min = o.q_min;
  double m_min = o.m_min;
  auto raise_validity = [&](const SpaceMappingIteration& it) {
    const auto& p = it.candidate.geometry.cvca;
    if (std::isfinite(it.k_F_measured) && it.k_F_measured <= 0)
      m_min = std::min(1.0, std::max(m_min, o.reversal_raise * p.l_m / p.s));
  };
  raise_validity(res.iterations.front());
  std::optional<std::size_t> redesign_pass, current_pass;  // first passing iteration of each route
  for (std::size_t k = 1; k <= o.max_iterations; ++k) {
    const std::vector<CorrectionSample> samples = correction_samples(res.iterations);
    // No design with a positive force yet (the start reversed): the uncorrected circuit with the
    // raised validity bound designs the first sample.
    if (samples.empty()) {
      res.correction = ModelCorrection{};
      res.correction.q_min = q_min;
      res.correction.m_min = m_min;
    } else {
      res.correction = fit_correction(samples, q_min, m_min);
    }
    DesignSettings sk = s;
    sk.correction = res.correction;
    sk.spec.F = F_N * (1 + o.force_margin);
    sk.family = FamilyRule::None;
    std::vector<SpaceMappingIteration> its;
    // Route "redesign": NSGA-II on the corrected circuit, its knee rounded (T5.33).
    std::string no_redesign;
    try {
      const OptimizeResult opt = run_optimize(sk);
      SpaceMappingIteration it;
      it.route = "redesign";
      for (const auto& row : opt.front) it.front.push_back({row.design.r, row.design.g, row.design.r_m});
      CandidateTemplate tmpl = candidate_template(sk);
      if (sk.round_to_mm) tmpl.stator_grid = common::units::mm;
      it.candidate.geometry = candidate_geometry(sk, tmpl, opt.rounded.geo);
      it.note = opt.rounded.note;
      its.push_back(std::move(it));
    } catch (const common::SolverError& e) {
      no_redesign = fmt::format("the corrected circuit has no feasible design ({})", e.what());
    }
    // Route "current": the start's geometry with J re-solved on the corrected circuit (the
    // circuit's F is linear in J): J = J_0 F_N (1 + margin) / (k_F(q_0) F_circuit,0), rounded up
    // to 0.1 A/mm^2 with round_to_mm; judged by the FEA like any design (P, saturation).
    // (Not when the start's force reverses: the reluctance force grows with I^2, more J cannot help.)
    if (!current_pass && res.iterations.front().k_F_measured > 0) {
      const SpaceMappingIteration& s0 = res.iterations.front();
      const mesh::CvcaParams& p0 = s0.candidate.geometry.cvca;
      const double J0 = circuit_geometry(p0).J;
      double J = J0 * sk.spec.F / (res.correction.force_factor(p0.l, p0.g) * s0.F_circuit);
      if (s.round_to_mm) J = std::ceil(J / (0.1 * common::units::A_per_mm2) - 1e-9) * (0.1 * common::units::A_per_mm2);
      if (std::isfinite(J) && J > 0) {
        SpaceMappingIteration it;
        it.route = "current";
        it.candidate = s0.candidate;
        it.candidate.geometry.cvca.J = J;
        it.candidate.geometry.cvca.current_given = false;
        it.candidate.geometry.cvca.I = 0;
        if (J > s.bounds.J.hi * (1 + 1e-12))
          it.note = fmt::format("J = {:.2f} A/mm^2 is above [design] J_A_per_mm2_max = {:.2f} (Table 1's range of "
                                "the optimisation; the FEA judges P). ", J / common::units::A_per_mm2,
                                s.bounds.J.hi / common::units::A_per_mm2);
        its.push_back(std::move(it));
      }
    }
    std::vector<VerifyCandidate> cands;
    for (auto& it : its) {
      it.iteration = k;
      it.correction = res.correction;
      it.candidate.index = k;
      it.candidate.label = fmt::format("refine {} ({})", k, it.route);
      it.candidate.selected = true;
      cands.push_back(it.candidate);
    }
    const std::vector<CandidateVerdict> vs = fine(s, cands);
    res.fea_evaluations += cands.size();
    for (std::size_t i = 0; i < its.size(); ++i) {
      its[i].verdict = vs[i];
      measure(s, its[i]);
      common::log::info("space mapping {} ({}): k_F = {:.4f} + {:.4f} ln(l/g); l/g = {:.3f}, predicted {:.4f}, "
                        "measured {:.4f}; F_min = {:.2f} N", k, its[i].route, res.correction.a0, res.correction.a1,
                        its[i].q, its[i].k_F_predicted, its[i].k_F_measured, its[i].verdict.F_min);
      raise_validity(its[i]);
      if (accepted(vs[i])) {
        auto& slot = its[i].route == "redesign" ? redesign_pass : current_pass;
        if (!slot) slot = res.iterations.size() + i;
      }
    }
    for (auto& it : its) res.iterations.push_back(std::move(it));
    if (!no_redesign.empty()) res.last_redesign_failure = fmt::format("iteration {}: {}", k, no_redesign);
    if (redesign_pass) break;                       // the recommended (redesigned) design meets the force
    if (current_pass && !no_redesign.empty()) break;  // nothing left to redesign
    if (cands.empty()) {
      res.reason = fmt::format("iteration {}: {}; the start's J cannot be re-solved", k, no_redesign);
      break;
    }
  }
  // Converged: a route was accepted. Of the accepted designs the smaller actuator is chosen (its
  // envelope pi R_A^2 L_A: the paper's objectives r, g, r_m are its size), so a redesign that
  // meets the force with a larger actuator than the start's geometry at its re-solved J does not
  // replace it.
  res.redesign_converged = redesign_pass.has_value();
  if (redesign_pass || current_pass) {
    auto envelope = [&](std::size_t i) {
      const auto& p = res.iterations[i].candidate.geometry.cvca;
      return p.R_A() * p.R_A() * p.L_A();
    };
    std::size_t pick = redesign_pass ? *redesign_pass : *current_pass;
    if (redesign_pass && current_pass && envelope(*current_pass) < envelope(*redesign_pass)) pick = *current_pass;
    res.converged = true;
    res.best = pick;
    auto text = [&](std::size_t i) {
      const auto& it = res.iterations[i];
      return fmt::format("iteration {} ({}): F_min = {:.2f} N >= {:.4g} N over the stroke", it.iteration, it.route,
                         it.verdict.F_min, F_ok);
    };
    res.reason = text(pick);
    if (!redesign_pass)
      res.reason += res.last_redesign_failure.empty()
                        ? fmt::format("; no redesign was accepted (force met, nothing but saturation failing) in {} "
                                      "iterations", res.iterations.back().iteration)
                        : "; redesign: " + res.last_redesign_failure;
    else if (pick != *redesign_pass)
      res.reason += fmt::format("; chosen over the accepted redesign of {} (a larger actuator)", text(*redesign_pass));
  }
  if (!res.converged && res.reason.empty())
    res.reason = fmt::format("not converged in {} iterations: the best F_min is below {:.4g} N", o.max_iterations, F_ok);
  // The fit of all samples, the last included (reported).
  const auto samples = correction_samples(res.iterations);
  if (!samples.empty()) res.correction = fit_correction(samples, q_min, m_min);
  if (!res.converged) {
    res.best = res.iterations.size() - 1;
    double best_F = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < res.iterations.size(); ++i) {
      const double F = res.iterations[i].verdict.F_min;
      if (std::isfinite(F) && F > best_F) best_F = F, res.best = i;
    }
  }
  return res;
}

}  // namespace vca::design
