// solve_at (issue 11.3): one solve at x posed, meshed and solved as run_sweep() poses its
// positions, so that `vca solve` / `vca run`'s solve.json and the sweep's table.csv agree.
#include <gtest/gtest.h>

#include <cmath>

#include <vca/common/error.hpp>
#include <vca/postproc/solve_at.hpp>
#include <vca/postproc/sweep.hpp>
#include <vca/solver/newton.hpp>

#include "fixtures.hpp"

using namespace vca;
using namespace vca::postproc;

namespace {
SolveAtOptions options_of(const casefile::Case& c) {
  SolveAtOptions o;
  o.solver = c.solver;
  o.post = c.post;
  return o;
}
void expect_rel(double a, double b, double rel, const char* what) {
  EXPECT_LE(std::abs(a - b), rel * std::abs(b)) << what << ": " << a << " vs " << b;
}
}  // namespace

TEST(SolveAt, AgreesWithTheSweepRowAtTheSameX) {
  const casefile::Case& c = test::paper_case();
  SweepOptions so = casefile::sweep_options(c);
  so.x = {10e-3, 10.5e-3, 11e-3};
  so.progress = false;
  const SweepResult sw = run_sweep(c.model, so);
  SolveAtOptions o = options_of(c);
  o.mesh_x = so.x.front();
  // The first position of a sweep block: the same mesh, problem, start and sequence, bit for bit.
  const SolveAt r = solve_at(c.model, 10e-3, o);
  ASSERT_TRUE(r.ok()) << r.row.reason;
  const SweepRow& s = sw.rows[0];
  EXPECT_EQ(r.mesh().num_triangles(), sw.mesh->num_triangles());
  EXPECT_EQ(r.solution.dofs, sw.dofs);
  EXPECT_EQ(r.row.F_lorentz, s.F_lorentz);
  EXPECT_EQ(r.row.F_stress, s.F_stress);
  EXPECT_EQ(r.row.psi, s.psi);
  EXPECT_EQ(r.row.psi_magnet, s.psi_magnet);
  EXPECT_EQ(r.row.kB_exact, s.kB_exact);
  EXPECT_EQ(r.row.L_inc, s.L_inc);
  EXPECT_EQ(r.row.L_app, s.L_app);
  EXPECT_EQ(r.row.coenergy, s.coenergy);
  EXPECT_EQ(r.row.sat.saturated, s.sat.saturated);
  EXPECT_EQ(r.row.sat.sat_region, s.sat.sat_region);
  EXPECT_EQ(r.row.sat.sat_region_fraction, s.sat.sat_region_fraction);
  // A single solve has no neighbours: no virtual-work force, no central-difference k_B.
  EXPECT_TRUE(std::isnan(r.row.F_virtual));
  EXPECT_TRUE(std::isnan(r.row.kB));
  // Further into a block the sweep starts from an extrapolated field: the same answer within the
  // Newton tolerance.
  const SolveAt r2 = solve_at(c.model, 11e-3, o);
  expect_rel(r2.row.F_lorentz, sw.rows[2].F_lorentz, 1e-9, "F_lorentz at 11 mm");
  expect_rel(r2.row.psi, sw.rows[2].psi, 1e-9, "psi at 11 mm");
  expect_rel(r2.row.L_inc, sw.rows[2].L_inc, 1e-7, "L_inc at 11 mm");
}

TEST(SolveAt, FailureIsAStatusWhenAskedAndAnErrorOtherwise) {
  const casefile::Case& c = test::paper_case();
  SolveAtOptions o = options_of(c);
  o.solver.newton.max_iterations = 1;
  EXPECT_THROW(solve_at(c.model, 0.0, o), common::SolverError);
  o.throw_on_failure = false;
  const SolveAt r = solve_at(c.model, 0.0, o);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.row.status, 1);
  EXPECT_FALSE(r.row.reason.empty());
  EXPECT_TRUE(std::isnan(r.row.F_lorentz));
}

TEST(SolveAt, PositionIsCheckedLikeTheCasesXmm) {
  const casefile::Case& c = test::paper_case();
  const SolveAtOptions o = options_of(c);
  EXPECT_THROW(solve_at(c.model, std::nan(""), o), common::InputError);
  EXPECT_THROW(solve_at(c.model, 66e-3, o), common::InputError);
  EXPECT_THROW(solve_at(c.model, -1e-3, o), common::InputError);
}
