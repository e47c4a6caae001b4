// The one candidate mapping (design -> [cvca]): the paper's Table 3 through it is
// cases/paper_cvca.toml itself; lengths land on the 1 um grid with no sliver and x3 + l_m >= s
// exact; the safety factor lowers the stator's flux density; thin features are reported; the
// [cvca] text reproduces the geometry through the real case loader; the analytic prediction is
// the forward circuit with the FEA's sign.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <unistd.h>

#include <vca/common/constants.hpp>
#include <vca/common/error.hpp>
#include <vca/design/candidate_geometry.hpp>
#include <vca/design/cvca_front.hpp>
#include <vca/design/paper_check.hpp>
#include <vca/casefile/case.hpp>

using namespace vca::design;
using vca::common::constants::pi;
namespace fs = std::filesystem;

namespace {

// The only two places these tests call the case loader (vca::casefile::load_case).
vca::casefile::Case paper_file() { return vca::casefile::load_case(std::string(VCA_SOURCE_DIR) + "/cases/paper_cvca.toml"); }
vca::mesh::CvcaParams load_cvca_text(const std::string& name, const std::string& cvca_text) {
  const fs::path file = fs::path(::testing::TempDir()) / (name + "_" + std::to_string(::getpid()) + ".toml");
  std::ofstream(file) << "[case]\nname = \"" << name << "\"\n\n" << cvca_text;
  const auto c = vca::casefile::load_case(file);
  fs::remove(file);
  EXPECT_TRUE(c.model.cvca.has_value());
  return *c.model.cvca;
}

DesignSettings settings() {
  DesignSettings s;  // paper defaults, N42 line, working point at its maximum-energy point
  const auto wp = max_energy_point(s.line);
  s.spec.H_m = wp.H_m;
  s.spec.B_m = wp.B_m;
  return s;
}

bool on_grid(double v, double grid = 1e-6) {
  const double n = std::round(v / grid);
  return (n / std::round(1e-3 / grid)) * 1e-3 == v;  // exactly what the reader makes of n um
}

// Every field of CvcaParams, bit for bit (or to @p rel where the text has 12 digits).
void expect_same(const vca::mesh::CvcaParams& a, const vca::mesh::CvcaParams& b, bool stator = true, double rel = 0) {
  auto eq = [&](double x, double y, const char* what) {
    if (rel == 0)
      EXPECT_EQ(x, y) << what;
    else
      EXPECT_NEAR(x, y, rel * std::abs(y)) << what;
  };
  EXPECT_EQ(a.r, b.r);
  EXPECT_EQ(a.g, b.g);
  EXPECT_EQ(a.r_m, b.r_m);
  EXPECT_EQ(a.l_m, b.l_m);
  EXPECT_EQ(a.l, b.l);
  EXPECT_EQ(a.c, b.c);
  EXPECT_EQ(a.c_in, b.c_in);
  EXPECT_EQ(a.s, b.s);
  EXPECT_EQ(a.x, b.x);
  eq(a.N, b.N, "N");
  EXPECT_EQ(a.current_given, b.current_given);
  if (a.current_given)
    eq(a.I, b.I, "I");
  else
    eq(a.J, b.J, "J");
  if (stator) {
    EXPECT_EQ(a.x1, b.x1);
    EXPECT_EQ(a.x2, b.x2);
    EXPECT_EQ(a.x3, b.x3);
  }
  eq(a.direction, b.direction, "direction");
  EXPECT_EQ(a.coil_sign, b.coil_sign);
  EXPECT_EQ(a.core_material, b.core_material);
  EXPECT_EQ(a.magnet_material, b.magnet_material);
  EXPECT_EQ(a.coil_material, b.coil_material);
}

bool has_warning(const CandidateGeometry& cg, const std::string& text) {
  for (const auto& w : cg.warnings)
    if (w.find(text) != std::string::npos) return true;
  return false;
}

}  // namespace

// The exactness test. Table 3's variables through the mapping with the case as template
// give the case's [cvca]. The stator: paper_cvca.toml's x1..x3 = 6, 5, 6 mm were chosen by hand,
// not by the flux rule (6.5, 4.39, 6.5 mm), so a mapping that always applied the rule could never
// reproduce the case. The template's keep_stator says "this candidate *is* the case's design:
// mesh its stator" (what `vca verify CASE` without --pareto does, case_candidate()); Pareto
// candidates get the rule. Checked both ways: with keep_stator every field is identical, bit for
// bit; with the rule every field but x1..x3 is, and x1..x3 are the rule's on the grid.
TEST(CandidateMapping, PaperTable3GivesTheCaseGeometry) {
  const auto file = paper_file();
  const auto& c = file.model;
  ASSERT_TRUE(c.cvca);
  const auto s = vca::casefile::design_settings(file);
  const CircuitGeometry t3 = paper_table3();

  CandidateTemplate t = candidate_template(s);
  t.keep_stator = true;
  const auto kept = candidate_geometry(s, t, t3);
  expect_same(kept.cvca, *c.cvca);
  EXPECT_NO_THROW(kept.cvca.validate("test"));
  EXPECT_EQ(kept.cvca.direction, -std::numbers::pi / 2);  // the case's "-z", not the +z default
  // The kept plate is thinner than the rule asks: said so; the kept shell is not.
  EXPECT_TRUE(has_warning(kept, "x1 = 6 mm (kept from the case) is thinner than the flux rule's 6.500 mm")) << kept.warnings.size();
  EXPECT_FALSE(has_warning(kept, "x2 ="));
  EXPECT_EQ(kept.warnings.size(), 1u);

  // case_candidate: the case's own design, same result.
  expect_same(case_candidate(s, *c.cvca).cvca, *c.cvca);

  // The flux rule: everything else identical; x1 = x3 = 6.5 mm, x2 = 4.3926 mm -> 4.393 mm (up).
  t.keep_stator = false;
  const auto ruled = candidate_geometry(s, t, t3);
  expect_same(ruled.cvca, *c.cvca, false);
  // (As the reader makes them of "6.5" and "4.393": n um = (n / 1000) * mm.)
  EXPECT_EQ(ruled.cvca.x1, 6.5 * 1e-3);
  EXPECT_EQ(ruled.cvca.x2, 4.393 * 1e-3);
  EXPECT_EQ(ruled.cvca.x3, 6.5 * 1e-3);
  EXPECT_NEAR(ruled.rule.x2, 4.3926e-3, 1e-7);
  EXPECT_TRUE(ruled.warnings.empty()) << ruled.warnings.front();
  EXPECT_DOUBLE_EQ(ruled.stator.R_A, ruled.cvca.R_A());
  EXPECT_DOUBLE_EQ(ruled.stator.L_A, ruled.cvca.L_A());
}

// Front designs (exact, unrounded) and perturbed ones: on the grid, buildable, no sliver between
// plate and coil, plate and shell at or below B_limit for the rule's flux.
TEST(CandidateMapping, SnapsToTheGridWithoutSlivers) {
  const auto s = settings();
  const CandidateTemplate t = candidate_template(s);
  int raised = 0;
  for (double g_mm = 2.3; g_mm < 40; g_mm *= 1.07) {
    const auto fp = cvca_front_point(s.spec, s.bounds, g_mm * 1e-3);
    ASSERT_TRUE(fp);
    const auto d = evaluate_circuit(s.spec, fp->var);
    for (double lm_shift : {0.0, 1.0, -1.0}) {
      CircuitGeometry geo = geometry_of(d);
      // Put x1's rule value a few nm from s - l_m: the 30 nm sliver of the issue.
      const double x1 = stator_flux(s, geo.r_m, s.spec.B_m) / (2 * pi * geo.r * s.B_limit);
      if (lm_shift != 0) geo.l_m = s.spec.s - x1 + lm_shift * 3e-8;
      const auto cg = candidate_geometry(s, t, geo);
      const auto& p = cg.cvca;
      ASSERT_NO_THROW(p.validate("test")) << g_mm;
      for (double v : {p.r, p.g, p.r_m, p.l_m, p.l, p.c, p.c_in, p.s, p.x1, p.x2, p.x3, p.x})
        EXPECT_TRUE(on_grid(v)) << v;
      EXPECT_LE(p.r_m, p.r);
      EXPECT_TRUE(p.r_m == p.r || p.r - p.r_m >= t.feature_warn - 1e-12) << g_mm;
      const double gap = p.x3 + p.l_m - p.s;
      EXPECT_TRUE(std::abs(gap) < 1e-12 || gap >= t.feature_warn - 1e-12) << g_mm << " " << gap;
      EXPECT_GE(p.x3, cg.rule.x3 - 1e-15);
      if (has_warning(cg, "x3 raised")) ++raised;
      EXPECT_LE(cg.rule.Phi / (2 * pi * p.r * p.x1), s.B_limit * (1 + 1e-12));
      const double ri = p.r + p.g;
      EXPECT_LE(cg.rule.Phi / (pi * (p.R_A() * p.R_A() - ri * ri)), s.B_limit * (1 + 1e-9));
      // Snapping moves a length by at most half a grid step (x1..x3 by at most one step up).
      EXPECT_NEAR(p.r, geo.r, 0.5e-6 + 1e-15);
      EXPECT_NEAR(p.l_m, geo.l_m, 0.5e-6 + 1e-15);
      EXPECT_LE(p.x1 - cg.rule.x1, 1e-6);
      EXPECT_GE(p.x1, cg.rule.x1 - 1e-15);
    }
  }
  EXPECT_GT(raised, 0);  // the near-sliver cases did occur and were closed
}

TEST(CandidateMapping, SafetyFactorLowersTheStatorFluxDensity) {
  auto s = settings();
  const CircuitGeometry geo = paper_table3();
  const auto one = candidate_geometry(s, candidate_template(s), geo);
  s.stator_safety_factor = 1.25;
  const auto more = candidate_geometry(s, candidate_template(s), geo);
  EXPECT_NEAR(more.rule.x1, 1.25 * one.rule.x1, 1e-15);
  EXPECT_NEAR(more.rule.Phi * 1.25 / (2 * pi * geo.r * more.rule.x1), s.B_limit, 1e-12);
  EXPECT_GT(more.cvca.x2, one.cvca.x2);
  s.stator_safety_factor = 0;
  EXPECT_THROW(candidate_geometry(s, candidate_template(s), geo), vca::common::InputError);
}

TEST(CandidateMapping, WarnsAboutFeaturesBelowTheMeshSize) {
  const auto s = settings();
  CircuitGeometry geo = paper_table3();
  geo.l = 0.3e-3;
  geo.r_m = geo.r - 0.1e-3;
  auto t = candidate_template(s);
  const auto cg = candidate_geometry(s, t, geo);
  EXPECT_TRUE(has_warning(cg, "l = 0.3 mm (pole-piece thickness) is thinner than the local mesh size 0.5 mm"));
  // The 0.1 mm ring beside the magnet is closed (r_m = r), and said so.
  EXPECT_EQ(cg.cvca.r_m, cg.cvca.r);
  EXPECT_TRUE(has_warning(cg, "r_m raised from 14.9 to r = 15 mm: the air ring r - r_m = 0.1 mm")) << cg.warnings.front();
  EXPECT_FALSE(has_warning(cg, "(air ring beside the magnet)"));
  // Not closed on request: reported.
  t.close_slivers = false;
  const auto open = candidate_geometry(s, t, geo);
  EXPECT_EQ(open.cvca.r_m, 14.9 * 1e-3);
  EXPECT_TRUE(has_warning(open, "r - r_m = 0.1 mm (air ring beside the magnet)"));
  t.close_slivers = true;
  // A finer mesh size: no warning for those.
  t.feature_warn = 0.05e-3;
  EXPECT_TRUE(candidate_geometry(s, t, geo).warnings.empty());
  // g <= c: said so (and validate() refuses it).
  geo = paper_table3();
  geo.g = 2e-3;
  const auto bad = candidate_geometry(s, candidate_template(s), geo);
  EXPECT_TRUE(has_warning(bad, "g - c = 0 mm (coil thickness) is not positive"));
  EXPECT_THROW(bad.cvca.validate("test"), vca::common::InputError);
  // Template with other c or s than the design was optimised for.
  t = candidate_template(s);
  t.base.c = 1.5e-3;
  t.base.c_in = 0.75e-3;
  EXPECT_TRUE(has_warning(candidate_geometry(s, t, paper_table3()), "c = 1.5 mm differs from [design] c_mm = 2 mm"));
}

TEST(CandidateMapping, TemplateTakesTheCaseAndTheOptimisation) {
  auto s = settings();
  vca::mesh::CvcaParams cv;
  cv.direction = -std::numbers::pi / 2;
  cv.coil_sign = -1;
  cv.c = 2e-3;
  cv.c_in = 0.5e-3;
  cv.x = 3e-3;
  cv.N = 500;
  s.case_cvca = cv;
  s.spec.N = 600;  // [design] N overrides
  auto t = candidate_template(s);
  EXPECT_EQ(t.base.direction, cv.direction);
  EXPECT_EQ(t.base.coil_sign, -1);
  EXPECT_EQ(t.base.c_in, 0.5e-3);  // same c: the case's split
  EXPECT_EQ(t.base.x, 3e-3);
  EXPECT_EQ(t.base.N, 600);
  s.spec.c = 3e-3;  // other c: split in halves
  t = candidate_template(s);
  EXPECT_EQ(t.base.c, 3e-3);
  EXPECT_EQ(t.base.c_in, 1.5e-3);
  // to_cvca_params (unsnapped assembly) carries the same template fields.
  const auto p = to_cvca_params(s, paper_table3(), size_stator(s, paper_table3(), 1e-3, false));
  EXPECT_EQ(p.direction, cv.direction);
  EXPECT_EQ(p.coil_sign, -1);
  EXPECT_EQ(p.x, 3e-3);
}

// cvca_toml_text -> [case] file -> casefile::load_case -> the same CvcaParams: lengths bit for bit
// (on the grid), J / I, N and the magnetisation angle to 1e-12.
TEST(CvcaToml, RoundTripsThroughTheCaseLoader) {
  const auto s = settings();
  CandidateTemplate t = candidate_template(s);
  t.base.direction = -std::numbers::pi / 2;
  t.base.coil_sign = -1;
  t.base.c_in = 0.7e-3;
  t.base.x = 12.345e-3;
  t.base.core_material = "steel_1010";
  const auto fp = cvca_front_point(s.spec, s.bounds, 7.3e-3);
  ASSERT_TRUE(fp);
  const auto p = candidate_geometry(s, t, geometry_of(evaluate_circuit(s.spec, fp->var))).cvca;
  const std::string text = cvca_toml_text(p);
  EXPECT_NE(text.find("magnetisation = \"-z\""), std::string::npos) << text;
  EXPECT_NE(text.find("current_direction = \"-phi\""), std::string::npos) << text;
  EXPECT_NE(text.find("c_in_mm = 0.7\n"), std::string::npos) << text;
  expect_same(load_cvca_text("roundtrip_j", text), p, true, 1e-12);

  // Given current, an oblique magnet.
  auto q = p;
  q.current_given = true;
  q.I = 3.21987654321;
  q.direction = 30 * std::numbers::pi / 180;
  q.coil_sign = 1;
  const std::string text2 = cvca_toml_text(q);
  EXPECT_EQ(text2.find("J_A_per_mm2"), std::string::npos);
  EXPECT_NE(text2.find("magnetisation = 30\n"), std::string::npos) << text2;
  expect_same(load_cvca_text("roundtrip_i", text2), q, true, 1e-12);
}

TEST(AnalyticPrediction, ForwardCircuitWithTheFeaSign) {
  const auto s = settings();
  vca::mesh::CvcaParams p;  // Table 3 geometry, +z, +phi (the CvcaParams defaults)
  const auto a = analytic_prediction(s, p);
  const auto t3 = check_table3(s.spec, s.line, s.bounds);
  EXPECT_NEAR(a.forward.B_g, t3.forward.B_g, 1e-12);
  EXPECT_NEAR(a.forward.F, t3.forward.F, 1e-12);
  EXPECT_NEAR(a.forward.F, 17.3, 0.05);  // docs/theory.md 5.3 item 6
  EXPECT_NEAR(a.forward.P, coil_power(s.spec.rho, p.J, p.r, p.g, p.c, p.l, p.s), 1e-12);
  EXPECT_NEAR(a.forward.i_w, p.current(), 1e-12);
  EXPECT_EQ(a.force_sign, -1.0);  // +z magnet, +phi current: pulled in
  EXPECT_EQ(a.F_signed, -a.forward.F);
  p.direction = -std::numbers::pi / 2;
  EXPECT_EQ(analytic_prediction(s, p).force_sign, 1.0);
  p.coil_sign = -1;
  EXPECT_EQ(analytic_prediction(s, p).force_sign, -1.0);
  p.direction = 0;
  EXPECT_EQ(analytic_prediction(s, p).force_sign, 0.0);
  // A given current is the same as the J it implies.
  vca::mesh::CvcaParams q;
  q.current_given = true;
  q.I = q.J * q.coil_area() / q.N;
  EXPECT_NEAR(analytic_prediction(s, q).forward.F, t3.forward.F, 1e-9);
  EXPECT_NEAR(circuit_geometry(q).J, 6e6, 1e-6);
}
