// The sweep charts (sweep_plots.hpp, issue 16): which files, their sizes, the requirement line,
// one curve per current, gaps at failed positions. The plotted numbers themselves are SweepRow
// fields checked in test_sweep.cpp / test_force.cpp / test_inductance.cpp; here only the drawing.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include <vca/common/output_dir.hpp>
#include <vca/postproc/sweep.hpp>
#include <vca/postproc/sweep_plots.hpp>
#include <vca/raster/png.hpp>

#include "fixtures.hpp"

using namespace vca;
using namespace vca::postproc;

namespace {

std::size_t count_colour(const raster::Image& img, raster::Rgb8 c) {
  std::size_t n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) n += img.at(x, y) == c ? 1 : 0;
  return n;
}

std::filesystem::path write(const SweepResult& r, const std::string& name, const SweepPlotOptions& o,
                            std::vector<std::string>* names) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / name;
  std::filesystem::remove_all(dir);
  common::OutputDir out(dir);
  *names = write_sweep_plots(out, "plots/", r, o);
  out.commit();
  return dir / "plots";
}

/// Pixels of the requirement's red (214, 39, 40) at any anti-aliasing coverage a > 0.35 over
/// white: a c + 255 (1 - a) keeps g = b (red's g and b differ by 1) and r - g = 175 a > 60. No
/// other series colour meets both (orange's g - b = 113 a, brown's r - g = 54 a).
std::size_t count_red(const raster::Image& img) {
  std::size_t n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const raster::Rgb8 c = img.at(x, y);
      n += (int(c.r) - int(c.g) > 60 && std::abs(int(c.g) - int(c.b)) < 10) ? 1 : 0;
    }
  return n;
}

}  // namespace

TEST(SweepPlots, EveryChartAtItsSizeWithTheRequirementLine) {
  SweepOptions so;
  so.x = {20e-3, 25e-3, 30e-3, 35e-3};
  so.currents = {1.0, 1.8};
  so.progress = false;
  const SweepResult r = run_sweep(test::paper_case().model, so);
  SweepPlotOptions o;
  o.F_required = 15;
  o.width = 800;
  o.height = 500;
  std::vector<std::string> names;
  const auto dir = write(r, "sweep_plots_two_currents", o, &names);
  const std::vector<std::string> expected = {"force.png", "force_constant.png", "inductance.png", "iron_saturation.png",
                                             "magnet.png"};
  EXPECT_EQ(names, expected);
  for (const auto& n : expected) {
    const raster::Image img = raster::read_png(dir / n);
    const bool two_panels = n == "iron_saturation.png" || n == "magnet.png";
    EXPECT_EQ(img.width, two_panels ? 1280 : 800) << n;
    EXPECT_EQ(img.height, 500) << n;
  }
  // The requirement is the only red series on force.png (the currents take blue and orange).
  const raster::Image f = raster::read_png(dir / "force.png");
  EXPECT_GT(count_red(f), 100u);
  EXPECT_GT(count_colour(f, {31, 119, 180}), 100u);   // I = 1 A
  EXPECT_GT(count_colour(f, {255, 127, 14}), 100u);   // I = 1.8 A
}

TEST(SweepPlots, NoRequirementNoRedLineAndFailedRowsAreGaps) {
  SweepOptions so;
  so.x = {20e-3, 25e-3, 30e-3};
  so.progress = false;
  so.fail_rows_for_testing = {1};
  const SweepResult r = run_sweep(test::paper_case().model, so);
  ASSERT_EQ(r.failed(), 1u);
  std::vector<std::string> names;
  const auto dir = write(r, "sweep_plots_failed_row", {}, &names);
  ASSERT_EQ(names.size(), 5u);
  const raster::Image f = raster::read_png(dir / "force.png");
  EXPECT_EQ(f.width, 1000);
  EXPECT_EQ(f.height, 600);
  // One current: Lorentz blue, stress orange, virtual green; red only for a requirement.
  EXPECT_EQ(count_red(f), 0u);
  // Rows 0 and 2 are not adjacent once row 1 failed: the Lorentz line breaks, leaving two points
  // only, which a polyline draws as nothing (no segment).
  EXPECT_LT(count_colour(f, {31, 119, 180}), 50u);
}
