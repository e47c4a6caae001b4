// The psi(x, i)/F(x, i) map of a real FEA sweep (issue 15, docs/theory.md (T6.25)): the paper
// case swept to 4 x its rated current, where the iron saturates, written as maps.csv by the
// sweep and read back by the dynamics module. Off-grid points are solved by the FEA on the same
// band mesh (the sweep meshes once, independently of the positions) and compared with the map.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <vca/casefile/case.hpp>
#include <vca/common/output_dir.hpp>
#include <vca/dynamics/flux_map.hpp>
#include <vca/postproc/sweep.hpp>

using namespace vca;

namespace {
const casefile::Case& paper_case() {
  static const casefile::Case c = casefile::load_case(std::string(VCA_SOURCE_DIR) + "/cases/paper_cvca.toml");
  return c;
}
postproc::SweepResult sweep(std::vector<double> x, std::vector<double> I) {
  postproc::SweepOptions so = casefile::sweep_options(paper_case());
  so.x = std::move(x);
  so.currents = std::move(I);
  so.progress = false;
  so.post.apparent_inductance = false;
  return postproc::run_sweep(paper_case().model, so);
}
}  // namespace

// Map: x = 20, 25, 30 mm by I = 0, +-1.8, +-3.6, +-5.4, +-7.2 A (rated 1.8 A; at 7.2 A the iron is
// saturated). FEA at the cell centres (22.5, 27.5 mm by +-0.9, +-2.7, +-4.5, +-6.3 A). The map's F
// between nodes carries the interpolation error only (the nodal data are the same mesh's, to the
// Newton tolerance ~1e-9): asserted |F_map - F_FEA| below a quarter of the error of bilinear
// interpolation of the F column (a second-order scheme; the map's is of higher order) and below
// 0.5 % of the largest force; psi and the inverse i(x, psi) likewise against the FEA's psi and
// current.
TEST(FluxMapFea, SaturatingPaperCaseOffGridForceMatchesTheFea) {
  const std::vector<double> I = {-7.2, -5.4, -3.6, -1.8, 0.0, 1.8, 3.6, 5.4, 7.2};
  const postproc::SweepResult grid = sweep({20e-3, 25e-3, 30e-3}, I);
  ASSERT_EQ(grid.failed(), 0u);
  bool saturated = false;
  for (const auto& r : grid.rows) saturated = saturated || r.sat.saturated;
  EXPECT_TRUE(saturated) << "the test is meant to reach saturation";
  const auto dir = std::filesystem::path(::testing::TempDir()) / "fea_map";
  std::filesystem::remove_all(dir);
  {
    common::OutputDir out(dir);
    postproc::write_sweep_outputs(out, "", grid);
    out.commit();
  }
  const dynamics::FluxMap map = dynamics::read_flux_map(dir / "maps.csv");
  const std::vector<double> Ic = {-6.3, -4.5, -2.7, -0.9, 0.9, 2.7, 4.5, 6.3};
  const postproc::SweepResult off = sweep({22.5e-3, 27.5e-3}, Ic);
  ASSERT_EQ(off.failed(), 0u);
  // Bilinear interpolation of the grid's F at a cell centre: the mean of its four corners.
  auto F_grid = [&](std::size_t j, std::size_t k) {
    const std::size_t kk = static_cast<std::size_t>(std::find(grid.currents.begin(), grid.currents.end(), I[k]) -
                                                    grid.currents.begin());
    return grid.row(kk, j).F_lorentz;
  };
  double e_map = 0, e_bilin = 0, e_psi = 0, e_i = 0, F_max = 0, psi_span = 0;
  for (std::size_t j = 0; j < 2; ++j)
    for (std::size_t k = 0; k < Ic.size(); ++k) {
      const postproc::SweepRow& r = off.row(k, j);
      const dynamics::MapPoint p = map.at(r.x, r.I);
      const double bil = 0.25 * (F_grid(j, k) + F_grid(j + 1, k) + F_grid(j, k + 1) + F_grid(j + 1, k + 1));
      e_map = std::max(e_map, std::abs(p.Wx - r.F_lorentz));
      e_bilin = std::max(e_bilin, std::abs(bil - r.F_lorentz));
      e_psi = std::max(e_psi, std::abs(p.Wi - r.psi));
      e_i = std::max(e_i, std::abs(map.current(r.x, r.psi) - r.I));
      F_max = std::max(F_max, std::abs(r.F_lorentz));
      psi_span = std::max(psi_span, std::abs(r.psi - r.psi_magnet));
      std::printf("  x %.1f mm I %+.1f A: F_FEA %+.4f N, map %+.4f N, bilinear %+.4f N; psi err %.2e Wb%s\n",
                  r.x * 1e3, r.I, r.F_lorentz, p.Wx, bil, p.Wi - r.psi, r.sat.saturated ? " (saturated)" : "");
    }
  std::printf("  max |F_map - F_FEA| %.3e N, bilinear %.3e N, F_max %.2f N; psi %.3e Wb, i(x, psi) %.3e A\n", e_map,
              e_bilin, F_max, e_psi, e_i);
  EXPECT_LT(e_map, 0.25 * e_bilin);
  EXPECT_LT(e_map, 5e-3 * F_max);
  EXPECT_LT(e_psi, 5e-3 * psi_span);
  EXPECT_LT(e_i, 5e-3 * 7.2);
}
