// Issue 17: the space-mapping correction (T5.41-T5.43), its loop on a problem whose analytic
// model is off by a known factor, the iron volume (T5.40), the [refine] reader's bounds.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <vca/casefile/case.hpp>
#include <vca/test_support/paper_case.hpp>
#include <vca/design/candidate_geometry.hpp>
#include <vca/design/cvca_problem.hpp>
#include <vca/design/model_correction.hpp>
#include <vca/design/space_mapping.hpp>
#include <vca/design/stator_sizing.hpp>

using namespace vca;
using namespace vca::design;

namespace {

const casefile::Case& paper() { return test::paper_case(); }

// A stand-in fine model: min_x F = k(l/g) x the circuit's force, B_g likewise (no FEA).
FineModel off_by(double a0, double a1) {
  return [a0, a1](const DesignSettings& s, const std::vector<VerifyCandidate>& cands) {
    std::vector<CandidateVerdict> out;
    for (const auto& c : cands) {
      const auto& p = c.geometry.cvca;
      const AnalyticPrediction an = analytic_prediction(s, p);
      CandidateVerdict v;
      const double k = a0 + a1 * std::log(p.l / p.g);
      v.F_analytic = an.forward.F;
      v.F_min = k * an.forward.F;
      v.F_max = v.F_min;
      v.B_g_analytic = an.B_g;
      v.B_g_fea = 0.9 * an.B_g;
      v.P_fea = an.forward.P;
      v.pass = v.F_min >= s.spec.F;
      if (!v.pass) v.reasons = {"force_below_requirement"}, v.details = {"below"};
      out.push_back(v);
    }
    return out;
  };
}

DesignSettings fast_settings() {
  DesignSettings s = casefile::design_settings(paper());
  s.nsga.population = 200;  // the loop's logic, not the front's last digits
  return s;
}

// The loop from the paper's own design with the stand-in fine model.
SpaceMappingResult map_paper_design(const DesignSettings& s, const SpaceMappingOptions& o, const FineModel& fine) {
  const VerifyCandidate start = case_candidates(s, *paper().model.cvca).front();
  return run_space_mapping(s, start, fine(s, {start}).front(), o, fine);
}

}  // namespace

// (T5.42) Samples of an exact k = 0.7 + 0.15 ln q are fitted exactly; one ratio gives no slope
// and the factor of the sample.
TEST(ModelCorrection, FitRecoversALogLinearFactorExactly) {
  std::vector<CorrectionSample> s;
  for (double q : {0.4, 0.9, 1.7, 3.0}) s.push_back({q * 4e-3, 4e-3, 0.7 + 0.15 * std::log(q), 0.8});
  const ModelCorrection c = fit_correction(s, 0.5);
  EXPECT_NEAR(c.a0, 0.7, 1e-12);
  EXPECT_NEAR(c.a1, 0.15, 1e-12);
  EXPECT_NEAR(c.b0, 0.8, 1e-12);
  EXPECT_NEAR(c.b1, 0.0, 1e-12);
  EXPECT_EQ(c.q_min, 0.5);
  EXPECT_NEAR(c.force_factor(2e-3, 4e-3), 0.7 + 0.15 * std::log(0.5), 1e-12);
  const ModelCorrection one = fit_correction({{6e-3, 5e-3, 0.61, std::nan("")}}, 0);
  EXPECT_EQ(one.a1, 0.0);
  EXPECT_DOUBLE_EQ(one.a0, 0.61);
  EXPECT_EQ(one.b0, 1.0);  // no k_B measured: identity
  // Noisy samples: the fit passes through the last one (zeroth-order output space mapping).
  const ModelCorrection n = fit_correction({{2e-3, 4e-3, 0.5, 1}, {6e-3, 4e-3, 0.9, 1}, {4e-3, 4e-3, 0.75, 1}}, 0);
  EXPECT_NEAR(n.force_factor(4e-3, 4e-3), 0.75, 1e-12);
  EXPECT_THROW(fit_correction({}, 0), std::invalid_argument);
}

// The identity correction is the paper's problem bit for bit; a factor k asks the circuit for
// F_N / k (r grows), and q_min adds the validity constraint l >= q_min g (T5.43).
TEST(ModelCorrection, CorrectedProblemAsksTheCircuitForFOverK) {
  const DesignSettings s = casefile::design_settings(paper());
  const CvcaProblem plain(s.spec, s.bounds, s.limits), ident(s.spec, s.bounds, s.limits, ModelCorrection{});
  ModelCorrection half;
  half.a0 = 0.5;
  half.q_min = 0.5;
  const CvcaProblem corr(s.spec, s.bounds, s.limits, half);
  EXPECT_EQ(plain.n_constraints(), 6u);
  EXPECT_EQ(corr.n_constraints(), 7u);
  const double x[4] = {1.2, 6e6, 30e-3, 6e-3};  // B_g, J, l_m, l
  double f1[3], f2[3], f3[3], g3[7];
  EXPECT_EQ(plain.evaluate(x, f1), ident.evaluate(x, f2));
  for (int k = 0; k < 3; ++k) EXPECT_EQ(f1[k], f2[k]);
  corr.evaluate_constraints(x, f3, g3);
  CircuitSpec twice = s.spec;
  twice.F = 2 * s.spec.F;
  const CircuitDesign d = evaluate_circuit(twice, CvcaProblem::variables(x));
  EXPECT_DOUBLE_EQ(f3[0], d.r);
  EXPECT_DOUBLE_EQ(f3[1], d.g);
  const double g = gap_from_ampere(s.spec.H_m, 30e-3, 1.2);
  EXPECT_NEAR(g3[6], (0.5 * g - 6e-3) / 1e-3, 1e-12);
}

// Space mapping on a problem whose analytic model is off by a known factor recovers the factor
// and ends with a design whose "FEA" force meets the requirement (the stand-in model is the
// circuit times k, so the corrected circuit at F_N (1 + margin) gives F_N (1 + margin)).
TEST(SpaceMapping, RecoversAKnownFactorAndMeetsTheForce) {
  const DesignSettings s = fast_settings();
  SpaceMappingOptions o;
  o.max_iterations = 4;
  const SpaceMappingResult r = map_paper_design(s, o, off_by(0.8, 0.0));
  ASSERT_TRUE(r.converged) << r.reason;
  ASSERT_GE(r.iterations.size(), 2u);
  EXPECT_NEAR(r.correction.a0, 0.8, 1e-12);
  EXPECT_NEAR(r.correction.a1, 0.0, 1e-12);
  EXPECT_NEAR(r.correction.b0, 0.9, 1e-12);
  const auto& last = r.iterations[r.best];
  EXPECT_NEAR(last.k_F_measured, 0.8, 1e-12);
  EXPECT_NEAR(last.k_F_predicted, 0.8, 1e-12);
  // J is rounded up to 0.1 A/mm^2 (T5.33): F_min in [F_N (1 + margin), +1 J step].
  EXPECT_GE(last.verdict.F_min, s.spec.F * (1 + o.force_margin) * (1 - 1e-9));
  EXPECT_LE(last.verdict.F_min, s.spec.F * (1 + o.force_margin) * (1 + 0.1 / 5.0));
  EXPECT_EQ(r.fea_evaluations, r.iterations.size());
}

// A factor that depends on l/g: after two distinct ratios the fitted form is the true one.
TEST(SpaceMapping, RecoversALogLinearFactor) {
  SpaceMappingOptions o;
  o.max_iterations = 6;
  const SpaceMappingResult r = map_paper_design(fast_settings(), o, off_by(0.75, 0.2));
  ASSERT_TRUE(r.converged) << r.reason;
  const auto samples = correction_samples(r.iterations);
  double lo = 1e9, hi = -1e9;
  for (const auto& x : samples) lo = std::min(lo, std::log(x.l / x.g)), hi = std::max(hi, std::log(x.l / x.g));
  if (hi - lo >= 0.05) {
    EXPECT_NEAR(r.correction.a0, 0.75, 1e-9);
    EXPECT_NEAR(r.correction.a1, 0.2, 1e-9);
  }
  for (const auto& it : r.iterations) {
    if (it.iteration > 0) {
      EXPECT_GE(it.q, o.q_min * (1 - 0.25)) << "validity l >= q_min g up to the mm rounding of g";
    }
  }
}

TEST(SpaceMapping, RefusesUnboundedIterations) {
  const DesignSettings s = fast_settings();
  const VerifyCandidate start = case_candidates(s, *paper().model.cvca).front();
  SpaceMappingOptions o;
  o.max_iterations = 0;
  EXPECT_THROW(run_space_mapping(s, start, CandidateVerdict{}, o, off_by(1, 0)), common::InputError);
  o.max_iterations = 51;
  EXPECT_THROW(run_space_mapping(s, start, CandidateVerdict{}, o, off_by(1, 0)), common::InputError);
}

// (T5.40) Paper case: r = 15, g = 5, x2 = 5 (R_A = 25), x1 = x3 = 6, l_m = 60, l = 6 mm:
// V = pi (25^2 6 + 15^2 (6 + 6) + (25^2 - 20^2)(78 - 6)) mm^3 = 22650 pi mm^3.
TEST(StatorSizing, IronVolumeIsTheSumOfThePlateYokePoleAndShell) {
  EXPECT_NEAR(iron_volume(*paper().model.cvca) / 1e-9, 22650 * std::numbers::pi, 1e-8);
  StatorSizingOptions o;
  o.max_evaluations = 0;
  const DesignSettings s = casefile::design_settings(paper());
  EXPECT_THROW(size_stator_by_fea(s, case_candidates(s, *paper().model.cvca).front(), o), common::InputError);
  o.max_evaluations = 501;
  EXPECT_THROW(size_stator_by_fea(s, case_candidates(s, *paper().model.cvca).front(), o), common::InputError);
}

// The sizing loop's bookkeeping on a cheap screening (2 positions, 4 evaluations): every entry
// of the constraint history is its own verdict's numbers by (T5.40), the floor is
// F_min,0 - slack |F_min,0| (the paper's design misses F_N), the start is the first evaluation.
TEST(StatorSizing, ConstraintHistoryIsTheVerdictsByTheStatedFormulas) {
  const DesignSettings s = casefile::design_settings(paper());
  const VerifyCandidate start = case_candidates(s, *paper().model.cvca).front();
  StatorSizingOptions o;
  o.screening = casefile::verify_options(paper());
  o.screening.positions = 2;
  o.screening.threads = 1;
  o.max_evaluations = 4;
  const StatorSizingResult r = size_stator_by_fea(s, start, o);
  const double F0 = r.start_verdict.F_min, t = o.screening.post.sat_threshold;
  ASSERT_LT(F0, 15.0);
  EXPECT_DOUBLE_EQ(r.F_floor, F0 - o.force_slack * std::abs(F0));
  ASSERT_EQ(r.history.size(), r.iterations);
  ASSERT_GE(r.iterations, 1u);
  EXPECT_LE(r.iterations, 4u);
  EXPECT_LE(r.fea_evaluations, r.iterations);
  const auto& first = r.history.front();
  EXPECT_NEAR(first.x1, start.geometry.cvca.x1, 1e-12);
  EXPECT_NEAR(first.x2, start.geometry.cvca.x2, 1e-12);
  EXPECT_NEAR(first.x3, start.geometry.cvca.x3, 1e-12);
  EXPECT_EQ(first.sat_fraction, r.start_verdict.sat_fraction_max);
  for (const auto& e : r.history) {
    mesh::CvcaParams p = start.geometry.cvca;
    p.x1 = e.x1, p.x2 = e.x2, p.x3 = e.x3;
    EXPECT_DOUBLE_EQ(e.V_iron, iron_volume(p));
    EXPECT_DOUBLE_EQ(e.c_sat, (e.sat_fraction - (t - o.saturation_margin)) / t);
    EXPECT_DOUBLE_EQ(e.c_F, (r.F_floor - e.F_min) / 15.0);
    EXPECT_EQ(e.feasible, e.status == "ok" && e.c_sat <= 0 && e.c_F <= 0);
  }
}
