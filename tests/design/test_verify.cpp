// FEA verification of candidates (issue 12): one constructed candidate per FAIL reason is flagged
// with that reason, a comfortable design passes, a candidate that cannot be meshed is marked
// while the others verify, and the results do not depend on the thread count.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include <fmt/format.h>

#include <vca/casefile/case.hpp>
#include <vca/test_support/paper_case.hpp>
#include <vca/design/verify.hpp>

using namespace vca;
using namespace vca::design;

namespace {

const casefile::Case& paper() { return test::paper_case(); }

VerifyOptions options(unsigned threads = 1) {
  VerifyOptions o = casefile::verify_options(paper());
  o.positions = 6;  // 0, 13, ..., 65 mm: enough to see each failure, cheap
  o.threads = threads;
  o.progress = false;
  EXPECT_EQ(o.F_required, 15.0);  // [design] F_N, P_max_W of the paper case
  EXPECT_EQ(o.P_max, 40.0);
  return o;
}

/// The paper's actuator with a stator thick enough not to saturate and J = 9 A/mm^2: F >= 15.7 N
/// over the stroke, P = 32 W (measured: the comfortable design).
mesh::CvcaParams comfortable() {
  mesh::CvcaParams p = *paper().model.cvca;
  p.J = 9e6;
  p.x1 = p.x3 = 10e-3;
  p.x2 = 8e-3;
  return p;
}

VerifyCandidate candidate(const mesh::CvcaParams& p, std::size_t index) {
  VerifyCandidate c;
  c.index = index;
  c.label = fmt::format("c{}", index);
  c.geometry = case_candidate(casefile::design_settings(paper()), p);
  return c;
}

bool has(const CandidateVerdict& v, const std::string& r) {
  return std::find(v.reasons.begin(), v.reasons.end(), r) != v.reasons.end();
}

}  // namespace

TEST(Verify, EachFailReasonIsFlaggedAndAComfortableDesignPasses) {
  std::vector<VerifyCandidate> cands;
  cands.push_back(candidate(comfortable(), 0));
  mesh::CvcaParams thin = comfortable();  // thin bottom plate -> saturated
  thin.x1 = 2e-3;
  cands.push_back(candidate(thin, 1));
  mesh::CvcaParams rev = comfortable();  // the optimiser's knee design (issue 12): l = 2 mm << g = 11 mm
  rev.r = rev.r_m = 9e-3;
  rev.g = 11e-3;
  rev.l_m = 29e-3;
  rev.l = 2e-3;
  rev.J = 6.1e6;
  rev.x1 = 4e-3, rev.x2 = 2e-3, rev.x3 = 36e-3;
  cands.push_back(candidate(rev, 2));
  mesh::CvcaParams demag = comfortable();  // a 1 mm magnet: permeance coefficient ~0.05
  demag.l_m = 1e-3;
  demag.l = 2e-3;
  demag.x3 = 64e-3;
  cands.push_back(candidate(demag, 3));
  mesh::CvcaParams weak = comfortable();  // undersized current -> force below the requirement
  weak.J = 3e6;
  cands.push_back(candidate(weak, 4));
  mesh::CvcaParams hot = comfortable();  // J = 11 A/mm^2: P = 49 W > 40 W
  hot.J = 11e6;
  cands.push_back(candidate(hot, 5));

  const auto vs = verify_candidates(casefile::design_settings(paper()), cands, options(2));
  ASSERT_EQ(vs.size(), cands.size());
  EXPECT_TRUE(vs[0].pass) << (vs[0].details.empty() ? "" : vs[0].details.front());
  EXPECT_GE(vs[0].F_min, 15.0);
  EXPECT_TRUE(has(vs[1], "saturated"));
  EXPECT_EQ(vs[1].sat_region, "bottom_plate");
  EXPECT_TRUE(has(vs[2], "force_reversal"));
  EXPECT_LT(vs[2].F_min, 0.0);
  EXPECT_GT(vs[2].F_max, 0.0);
  EXPECT_TRUE(has(vs[3], "demagnetised"));
  EXPECT_TRUE(has(vs[4], "force_below_requirement"));
  EXPECT_FALSE(has(vs[4], "saturated"));
  EXPECT_TRUE(has(vs[5], "power_above_limit"));
  for (const auto& v : vs) EXPECT_EQ(v.status, "ok");
  // The recommendation is a passing candidate.
  const auto rec = recommend(casefile::design_settings(paper()), cands, vs);
  ASSERT_TRUE(rec.has_value());
  EXPECT_TRUE(vs[*rec].pass);
}

TEST(Verify, AFailedCandidateIsMarkedAndTheOthersVerifyIdenticallyForAnyThreadCount) {
  std::vector<VerifyCandidate> cands = {candidate(comfortable(), 0), candidate(comfortable(), 1),
                                        candidate(*paper().model.cvca, 2)};
  VerifyOptions o1 = options(1), o2 = options(2);
  o1.break_candidates_for_testing = o2.break_candidates_for_testing = {1};
  const DesignSettings s = casefile::design_settings(paper());
  const auto a = verify_candidates(s, cands, o1), b = verify_candidates(s, cands, o2);
  EXPECT_EQ(a[1].status, "failed");
  EXPECT_TRUE(has(a[1], "solver_failed"));
  EXPECT_FALSE(a[1].failure.empty());
  EXPECT_EQ(a[0].status, "ok");
  EXPECT_EQ(a[2].status, "ok");
  // The paper's own design, as reconstructed: F below 15 N, bottom plate saturated (T3.16).
  EXPECT_TRUE(has(a[2], "force_below_requirement"));
  // Bit-identical verification.csv for 1 and 2 threads, ignoring wall_s (the last column).
  auto strip = [](std::string t) {
    std::string out;
    std::size_t pos = 0;
    while (pos < t.size()) {
      const std::size_t e = t.find('\n', pos);
      const std::string line = t.substr(pos, e - pos);
      out.append(line, 0, line.rfind(','));
      out.push_back('\n');
      pos = e == std::string::npos ? t.size() : e + 1;
    }
    return out;
  };
  EXPECT_EQ(strip(verification_csv_text(cands, a)), strip(verification_csv_text(cands, b)));
}
