// Issue 17 (slow): stator sizing by FEA on the paper's design removes the bottom plate's
// saturation with the smallest iron among the feasible stators of a coarse grid.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <limits>

#include <fmt/format.h>

#include <vca/casefile/case.hpp>
#include <vca/test_support/paper_case.hpp>
#include <vca/design/stator_sizing.hpp>

using namespace vca;
using namespace vca::design;

namespace {

const casefile::Case& paper() { return test::paper_case(); }

}  // namespace

TEST(StatorSizing, PaperDesignLeastIronWithoutSaturationBeatsTheCoarseGrid) {
  const DesignSettings s = casefile::design_settings(paper());
  const VerifyCandidate start = case_candidates(s, *paper().model.cvca).front();
  StatorSizingOptions o;
  o.screening = casefile::verify_options(paper());
  o.screening.positions = 5;  // 0, 16.25, ..., 65 mm: the bottom plate is at its worst from 39 mm on
  o.screening.threads = 1;
  o.max_evaluations = 30;
  const StatorSizingResult r = size_stator_by_fea(s, start, o);
  // The start: the bottom plate saturated (13.8 % > 10 %, docs/theory.md T3.16).
  EXPECT_EQ(r.start_verdict.sat_region, "bottom_plate");
  EXPECT_GT(r.start_verdict.sat_fraction_max, o.screening.post.sat_threshold);
  ASSERT_TRUE(r.feasible) << r.stop_reason;
  EXPECT_LE(r.best_verdict.sat_fraction_max, o.screening.post.sat_threshold - o.saturation_margin);
  EXPECT_GE(r.best_verdict.F_min, r.F_floor);
  EXPECT_EQ(r.iterations, r.history.size());
  EXPECT_LE(r.iterations, o.max_evaluations);

  // The coarse grid: x1 in 6..9, x2 in 2..5, x3 = s - l_m = 5 mm (the least the coil allows; the
  // yoke carries no flux-density requirement, T5.30), every stator checked by the same FEA.
  double V_grid = std::numeric_limits<double>::infinity();
  std::vector<VerifyCandidate> grid;
  for (double x1 : {6.0, 7.0, 8.0, 9.0})
    for (double x2 : {2.0, 3.0, 4.0, 5.0}) grid.push_back(with_stator(start, x1 * 1e-3, x2 * 1e-3, 5e-3));
  VerifyOptions go = o.screening;
  go.threads = 2;
  const auto vs = verify_candidates(s, grid, go);
  std::string table;
  for (std::size_t k = 0; k < grid.size(); ++k) {
    const bool ok = vs[k].status == "ok" && vs[k].sat_fraction_max <= o.screening.post.sat_threshold - o.saturation_margin &&
                    vs[k].F_min >= r.F_floor;
    table += fmt::format("x1 {:.0f} x2 {:.0f}: f {:.4f} ({}) F_min {:.3f} V {:.0f} {}\n", grid[k].geometry.cvca.x1 * 1e3,
                         grid[k].geometry.cvca.x2 * 1e3, vs[k].sat_fraction_max, vs[k].sat_region, vs[k].F_min,
                         iron_volume(grid[k].geometry.cvca) * 1e9, ok ? "feasible" : "");
    if (ok) V_grid = std::min(V_grid, iron_volume(grid[k].geometry.cvca));
  }
  ASSERT_TRUE(std::isfinite(V_grid)) << table;
  // COBYLA searches the continuum that holds the grid: its best is at most the grid's best (up to
  // its stopping tolerance, 0.5 % of the volume).
  EXPECT_LE(r.V_best, V_grid * 1.005) << table << fmt::format("COBYLA: {:.0f} mm^3 at x = {:.3f}, {:.3f}, {:.3f} mm",
                                                              r.V_best * 1e9, r.best.geometry.cvca.x1 * 1e3,
                                                              r.best.geometry.cvca.x2 * 1e3, r.best.geometry.cvca.x3 * 1e3);
  EXPECT_LT(r.V_best, r.V_start);
  std::cout << table
            << fmt::format("COBYLA: {:.0f} mm^3 at x = {:.3f}, {:.3f}, {:.3f} mm, f = {:.4f}, F_min = {:.3f} N, {} "
                           "evaluations ({} FEA), {}\n",
                           r.V_best * 1e9, r.best.geometry.cvca.x1 * 1e3, r.best.geometry.cvca.x2 * 1e3,
                           r.best.geometry.cvca.x3 * 1e3, r.best_verdict.sat_fraction_max, r.best_verdict.F_min,
                           r.iterations, r.fea_evaluations, r.stop_reason);
}
