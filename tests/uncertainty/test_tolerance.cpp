// A tolerance study whose answer is known (issue 18): with linear materials the coil force is
// affine in the remanence, F(x; B_r) = (B_r / B_r0) F_m(x) + F_c(x) (F_m from the magnet's
// field, F_c the coil's own reluctance force, independent of B_r; superposition), so with B_r
// scaled by (1 + d):
//   F_min(d) = F_min0 (1 + d) - d F_c(x*),   |F_c| <= F_reluctance_max of the verdict.
// The study (Br +-3 % uniform, and a shell thickness +-0.05 mm that barely matters in linear
// iron) must reproduce this per sample, rank Br first with SRC ~ 1, and give quantiles of the
// analytic distribution F_min0 (1 + U(-3 %, 3 %)) to within the LHS's stratum width.
// Also: the verdicts do not depend on the thread count (tolerance.csv identical but wall_s).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include <vca/casefile/case.hpp>
#include <vca/test_support/paper_case.hpp>
#include <vca/uncertainty/tolerance.hpp>

using namespace vca;
using namespace vca::uncertainty;

namespace {

const casefile::Case& paper() { return test::paper_case(); }

/// The paper case with a linear core (mu_r = 1000): everything is linear in the sources.
design::VerifyOptions linear_options(unsigned threads, std::size_t positions) {
  design::VerifyOptions o = casefile::verify_options(paper());
  mesh::MaterialSpec& core = o.materials.at(paper().model.cvca->core_material);
  core.kind = mesh::MaterialKind::Linear;
  core.mu_r = 1000;
  core.bh_H.clear();
  core.bh_B.clear();
  o.positions = positions;
  o.threads = threads;
  o.progress = false;
  return o;
}

ToleranceSpec br_and_shell(std::size_t samples, std::size_t positions) {
  ToleranceSpec s;
  Tolerance br;
  br.parameter = Parameter::Br;
  br.plus_minus = 0.03;
  Tolerance x2;
  x2.parameter = Parameter::ShellThickness;
  x2.plus_minus = 5e-5;
  s.tolerances = {br, x2};
  s.samples = samples;
  s.positions = positions;
  s.seed = 11;
  return s;
}

std::string without_wall(const std::string& csv) {
  std::istringstream in(csv);
  std::string line, out;
  while (std::getline(in, line)) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

}  // namespace

TEST(Tolerance, BrScalesTheForceLinearlyAndRanksFirst) {
  const std::size_t n = 16;
  const design::VerifyOptions o = linear_options(2, 3);
  const design::DesignSettings s = casefile::design_settings(paper());
  const ToleranceStudy st = plan_tolerance(s, *paper().model.cvca, o.materials, br_and_shell(n, 3), "test");
  ASSERT_EQ(st.candidates.size(), n + 1);
  const auto vs = design::verify_candidates(s, st.candidates, o);
  for (const auto& v : vs) ASSERT_EQ(v.status, "ok") << v.failure;
  const double F0 = vs[0].F_min, Fc = vs[0].F_reluctance_max;
  ASSERT_GT(F0, 5.0);
  ASSERT_LT(Fc, 0.1 * F0);  // magnet-dominated
  // Per sample: F_min = F0 (1 + d) - d F_c(x*), to the solver's tolerance, plus the shell's
  // effect (bounded by the regression below; in linear iron 0.05 mm of an unsaturated 5 mm
  // shell moves F by well under 1e-3 relative).
  double worst = 0;
  for (std::size_t i = 1; i <= n; ++i) {
    const double d = st.deviations[i - 1][0];
    EXPECT_NEAR(vs[i].F_min, F0 * (1 + d), std::abs(d) * Fc + 1e-3 * F0) << "sample " << i;
    worst = std::max(worst, std::abs(vs[i].F_min - F0 * (1 + d)));
  }
  const ToleranceAnalysis a = analyse(st, vs);
  const OutputStats& F = a.output("F_min_N");
  EXPECT_EQ(F.n, n);
  EXPECT_GT(F.r2, 0.999);
  ASSERT_EQ(F.ranking.front(), 0u);  // Br first
  EXPECT_GT(F.src[0], 0.99);
  EXPECT_LT(std::abs(F.src[1]), 0.1);
  EXPECT_NEAR(F.spearman[0], 1.0, 0.02);
  // The regression slope is dF_min/d(B_r / B_r0) = F0 - F_c(x*).
  EXPECT_NEAR(F.b[0], F0, Fc + 1e-3 * F0);
  // Quantiles: the analytic q-quantile is F0 (1 - t + 2 t q); LHS puts the sorted d_(k) in the
  // k-th stratum, so the type-7 sample quantile's probability is within 1/n of q: error
  // <= 2 t F0 / n, plus the per-sample bound above.
  const double t = 0.03;
  for (std::size_t k = 0; k < std::size(quantile_levels); ++k) {
    const double q = quantile_levels[k];
    EXPECT_NEAR(F.quantiles[k], F0 * (1 - t + 2 * t * q), 2 * t * F0 / double(n) + t * Fc + 1e-3 * F0) << "q " << q;
  }
  double worst_q = 0;
  for (std::size_t k = 0; k < std::size(quantile_levels); ++k)
    worst_q = std::max(worst_q, std::abs(F.quantiles[k] - F0 * (1 - t + 2 * t * quantile_levels[k])));
  // The figures of docs/validation.md ("Tolerance analysis").
  std::printf("F0 = %.4f N, F_c max = %.4f N, max |F_min - F0 (1 + d)| = %.2e N, SRC Br = %.5f, SRC x2 = %.2e, "
              "R^2 = %.6f, max quantile error %.4f N (bound %.4f N), std %.4f N (analytic %.4f N)\n",
              F0, Fc, worst, F.src[0], F.src[1], F.r2, worst_q, 2 * t * F0 / double(n) + t * Fc + 1e-3 * F0, F.std,
              F0 * t / std::sqrt(3.0));
  EXPECT_NEAR(F.mean, F0, t * F0 / double(n) + t * Fc + 1e-3 * F0);
  // The analytic standard deviation of F0 U(-t, t): F0 t / sqrt 3.
  EXPECT_NEAR(F.std, F0 * t / std::sqrt(3.0), 0.1 * F0 * t / std::sqrt(3.0));
}

TEST(Tolerance, ResultsDoNotDependOnTheThreadCount) {
  const design::DesignSettings s = casefile::design_settings(paper());
  const design::VerifyOptions o1 = linear_options(1, 2), o2 = linear_options(2, 2);
  const ToleranceStudy st = plan_tolerance(s, *paper().model.cvca, o1.materials, br_and_shell(4, 2), "test");
  const auto v1 = design::verify_candidates(s, st.candidates, o1), v2 = design::verify_candidates(s, st.candidates, o2);
  EXPECT_EQ(without_wall(tolerance_csv_text(st, v1)), without_wall(tolerance_csv_text(st, v2)));
  // And the plan is the same for the same seed.
  const ToleranceStudy again = plan_tolerance(s, *paper().model.cvca, o1.materials, br_and_shell(4, 2), "test");
  EXPECT_EQ(again.u, st.u);
  EXPECT_EQ(again.deviations, st.deviations);
}
