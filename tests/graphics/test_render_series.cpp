// Frames of a series (render::SeriesScale, `vca sweep --render`): one window, one colour bar and
// one flux per line for every frame, each equal to what the single images' own rules give over
// all frames; and PlotOptions::outlines (the coil window of a sweep's band mesh) drawn where given.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <vca/common/units.hpp>
#include <vca/render/colormap.hpp>
#include <vca/render/plot.hpp>
#include <vca/render/series.hpp>

#include "render_test_util.hpp"

namespace {

using namespace vca::render;
using vca::render::test::box_field;
using vca::render::test::channel_diff;
using vca::common::units::mm;

class RenderSeries : public vca::render::test::RendererTest {};

double ramp(double r, double z) { return 0.2 + 1.0 * z / (30 * mm) + 0.5 * r / (40 * mm); }

PlotOptions base(int w = 640, int h = 480) {
  PlotOptions o;
  o.width = w;
  o.height = h;
  o.title = "series";
  return o;
}

// The field as an ElementField: the nodal values at each element's own nodes.
std::vector<double> per_element_node(const vca::mesh::TriMesh& m, const std::vector<double>& nodal) {
  std::vector<double> out;
  for (std::size_t t = 0; t < m.num_triangles(); ++t)
    for (int k = 0; k < 6; ++k) out.push_back(nodal[static_cast<std::size_t>(k < 3 ? m.tri[t][k] : m.tri_mid[t][k - 3])]);
  return out;
}

// Two frames of uniform B_z = B0 (psi = B0 r^2 / 2) with B0 = 1 and 2, |B| = B0 * ramp. Alone, the
// frames get colour bars [0, 1.7] and [0, 3.4] T and flux spacings 2e-4 and 5e-4 Wb (nearest
// 1-2-5 value in log scale to 2 pi psi_max / 24: 2.09e-4 and 4.19e-4 Wb). The series takes the
// larger colour bar and the spacing of the range over both frames, psi in [0, 1.6e-3] Wb/rad:
// 2 pi 1.6e-3 / 24 = 4.19e-4 -> 5e-4 Wb.
TEST_F(RenderSeries, OneWindowColourBarAndFluxPerLineForAllFrames) {
  const auto f1 = box_field(2, [](double r, double) { return 0.5 * r * r; }, ramp);
  const auto f2 = box_field(2, [](double r, double) { return r * r; }, [](double r, double z) { return 2 * ramp(r, z); });
  const std::vector<double> B2 = per_element_node(f2.mesh, f2.B);
  const auto alone1 = renderer().flux_density(f1.mesh, f1.psi, f1.B, base());
  const auto alone2 = renderer().flux_density(f2.mesh, f2.psi, ElementField{B2}, base());
  EXPECT_NEAR(alone1.frame.cbar_hi, 1.7, 1e-12);
  EXPECT_NEAR(alone2.frame.cbar_hi, 3.4, 1e-12);
  EXPECT_NEAR(2 * std::numbers::pi * alone1.dpsi, 2e-4, 1e-16);
  EXPECT_NEAR(2 * std::numbers::pi * alone2.dpsi, 5e-4, 1e-16);

  SeriesScale scale(f1.mesh, base());
  EXPECT_THROW(scale.options(renderer()), std::logic_error);
  scale.add(f1.psi, f1.B);
  scale.add(f2.psi, ElementField{B2});
  EXPECT_EQ(scale.frames(), 2u);
  const PlotOptions o = scale.options(renderer());
  ASSERT_TRUE(o.window && o.B_max && o.flux_per_line);
  EXPECT_NEAR(*o.B_max, 3.4, 1e-12);
  EXPECT_NEAR(*o.flux_per_line, 5e-4, 1e-16);
  // The automatic window of a single image (here the whole box: the 8 % margin is cut at the mesh).
  EXPECT_DOUBLE_EQ(o.window->r0, alone2.frame.window.r0);
  EXPECT_DOUBLE_EQ(o.window->r1, alone2.frame.window.r1);
  EXPECT_DOUBLE_EQ(o.window->z0, alone2.frame.window.z0);
  EXPECT_DOUBLE_EQ(o.window->z1, alone2.frame.window.z1);

  const auto i1 = renderer().flux_density(f1.mesh, f1.psi, f1.B, o);
  const auto i2 = renderer().flux_density(f2.mesh, f2.psi, ElementField{B2}, o);
  for (const auto* img : {&i1, &i2}) {
    EXPECT_DOUBLE_EQ(img->frame.cbar_lo, 0.0);
    EXPECT_DOUBLE_EQ(img->frame.cbar_hi, 3.4);
    EXPECT_NEAR(2 * std::numbers::pi * img->dpsi, 5e-4, 1e-16);
    for (double p : img->psi_levels) EXPECT_NEAR(p / img->dpsi, std::round(p / img->dpsi), 1e-9);
  }
  // Lines at k * 5e-4 Wb of flux below 2 pi psi_max: frame 1 k = 1..10 (5.03e-3 Wb), frame 2
  // k = 1..20 (1.005e-2 Wb), the same levels where both have them.
  ASSERT_EQ(i1.psi_levels.size(), 10u);
  ASSERT_EQ(i2.psi_levels.size(), 20u);
  for (std::size_t k = 0; k < 10; ++k) EXPECT_DOUBLE_EQ(i1.psi_levels[k], i2.psi_levels[k]);
  // Same layout, and the colour bar with its labels is the same pixels in both frames.
  EXPECT_EQ(i1.frame.x0, i2.frame.x0);
  EXPECT_EQ(i1.frame.y1, i2.frame.y1);
  EXPECT_EQ(i1.frame.cbar_ticks, i2.frame.cbar_ticks);
  int differing = 0;
  for (int y = 0; y < 480; ++y)
    for (int x = static_cast<int>(i1.frame.cbar_x0) - 2; x < 640; ++x) differing += !(i1.image.at(x, y) == i2.image.at(x, y));
  EXPECT_EQ(differing, 0);
  // |B| = ramp in frame 1 is coloured on the series' scale: viridis(ramp / 3.4) at the centre.
  const int xc = static_cast<int>(i1.frame.x_of(20.5 * mm)), yc = static_cast<int>(i1.frame.y_of(15.5 * mm));
  const double r = i1.frame.r_of(xc + 0.5), z = i1.frame.z_of(yc + 0.5);
  EXPECT_LE(channel_diff(i1.image.at(xc, yc), viridis(ramp(r, z) / 3.4)), 3);
}

TEST_F(RenderSeries, WhatTheBaseFixesIsKept) {
  const auto f = box_field(1, [](double r, double) { return 0.5 * r * r; }, ramp);
  PlotOptions b = base();
  b.window = vca::mesh::Box{0, 19 * mm, 5 * mm, 25 * mm};
  b.B_max = 2.5;
  b.flux_per_line = 1e-4;
  SeriesScale scale(f.mesh, b);
  scale.add(f.psi, f.B);
  const PlotOptions o = scale.options(renderer());
  EXPECT_DOUBLE_EQ(o.window->r1, 19 * mm);
  EXPECT_DOUBLE_EQ(*o.B_max, 2.5);
  EXPECT_DOUBLE_EQ(*o.flux_per_line, 1e-4);
  // Without B_max: the max over the triangles meeting the window (r <= 19 mm, z <= 25 mm, cells of
  // 2 mm, so nodes up to r = 20, z = 26 mm): ramp(20 mm, 26 mm).
  b.B_max.reset();
  SeriesScale s2(f.mesh, b);
  s2.add(f.psi, f.B);
  EXPECT_NEAR(*s2.options(renderer()).B_max, ramp(20 * mm, 26 * mm), 1e-12);
}

TEST_F(RenderSeries, BadFramesAreRejected) {
  const auto f = box_field(2, [](double r, double) { return 0.5 * r * r; }, ramp);
  SeriesScale scale(f.mesh, base());
  const std::vector<double> short_psi(f.psi.begin(), f.psi.end() - 1);
  EXPECT_THROW(scale.add(short_psi, f.B), std::invalid_argument);
  const std::vector<double> short_elem(10, 1.0);
  EXPECT_THROW(scale.add(f.psi, ElementField{short_elem}), std::invalid_argument);
  EXPECT_EQ(scale.frames(), 0u);
}

// Uniform |B| = 1 T of a 2 T scale, psi constant (no flux lines): the background is viridis(0.5).
// An extra outline r in [10, 20] mm, z in [10, 20] mm is drawn in the region-outline colour
// (235, 235, 235) along its four edges; without it those pixels are background. The line is
// 1.4 px wide (anti-aliased): the pixel nearest its centre (<= 0.5 px away) is covered at least
// 1.4 / 2 + 0.5 - 0.5 = 0.7, so it is >= 70 % of the way from the background to the line colour
// (checked on the red channel, 33 -> 235; slack 0.05 for the rasteriser's coverage estimate).
TEST_F(RenderSeries, ExtraOutlinesAreDrawnWhereGiven) {
  const auto f = box_field(1, [](double, double) { return 1e-4; }, [](double, double) { return 1.0; });
  PlotOptions o = base(800, 600);
  o.window = vca::mesh::Box{0, 40 * mm, 0, 30 * mm};
  o.B_max = 2.0;
  const auto plain = renderer().flux_density(f.mesh, f.psi, f.B, o);
  o.outlines.push_back(vca::mesh::Polygon::rectangle({10 * mm, 20 * mm, 10 * mm, 20 * mm}));
  const auto with = renderer().flux_density(f.mesh, f.psi, f.B, o);
  const PlotFrame& fr = with.frame;
  const Rgb8 bg = viridis(0.5);
  ASSERT_LT(bg.r, 60);
  // Points on the four edges (away from the corners), and one inside.
  const std::vector<std::pair<double, double>> on = {{15, 10}, {20, 15}, {15, 20}, {10, 15}, {12, 20}, {20, 18}};
  double worst = 1;
  for (auto [r, z] : on) {
    const int i = static_cast<int>(std::floor(fr.x_of(r * mm))), j = static_cast<int>(std::floor(fr.y_of(z * mm)));
    double cover = 0;
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di) {
        const Rgb8 p = with.image.at(i + di, j + dj);
        cover = std::max(cover, (p.r - bg.r) / (235.0 - bg.r));
        EXPECT_LE(std::abs(p.r - p.g) + std::abs(p.r - p.b), std::abs(bg.r - bg.g) + std::abs(bg.r - bg.b) + 6)
            << "a blend of background and grey, nothing else";
      }
    EXPECT_GE(cover, 0.65) << "edge point r = " << r << " mm, z = " << z << " mm";
    worst = std::min(worst, cover);
    EXPECT_LE(channel_diff(plain.image.at(i, j), bg), 3) << "no outline without the option";
  }
  RecordProperty("worst_outline_coverage", std::to_string(worst));
  const int ic = static_cast<int>(fr.x_of(15 * mm)), jc = static_cast<int>(fr.y_of(15 * mm));
  EXPECT_LE(channel_diff(with.image.at(ic, jc), bg), 3) << "inside stays background";
  PlotOptions bad = o;
  bad.outlines = {vca::mesh::Polygon{{vca::mesh::Point(0.01, 0.01)}}};
  EXPECT_THROW(renderer().flux_density(f.mesh, f.psi, f.B, bad), std::invalid_argument);
}

}  // namespace

namespace {
// Same field and colours as above; the box split at r = 10 and 20 mm into "air" | "band" | "air"
// (triangles by centroid): the band's two vertical edges are outlined unless hidden_outlines
// names it. (Shown with the method of ExtraOutlinesAreDrawnWhereGiven: >= 70 % coverage.)
TEST_F(RenderSeries, HiddenOutlinesLeaveARegionsEdgesOut) {
  auto f = box_field(2, [](double, double) { return 1e-4; }, [](double, double) { return 1.0; });
  auto& m = f.mesh;
  m.regions.push_back(m.regions.front());
  m.regions.back().name = "band";
  for (std::size_t t = 0; t < m.num_triangles(); ++t) {
    const double r = m.centroid(t).x();
    if (r > 10 * mm && r < 20 * mm) m.tri_region[t] = 1;
  }
  PlotOptions o = base(800, 600);
  o.window = vca::mesh::Box{0, 40 * mm, 0, 30 * mm};
  o.B_max = 2.0;
  const auto shown = renderer().flux_density(m, f.psi, f.B, o);
  o.hidden_outlines = {"band"};
  const auto hidden = renderer().flux_density(m, f.psi, f.B, o);
  const Rgb8 bg = viridis(0.5);
  const PlotFrame& fr = shown.frame;
  for (double r : {10.0, 20.0})
    for (double z : {5.0, 15.0, 25.0}) {
      const int i = static_cast<int>(std::floor(fr.x_of(r * mm))), j = static_cast<int>(std::floor(fr.y_of(z * mm)));
      double cover = 0;
      int worst_hidden = 0;
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          cover = std::max(cover, (shown.image.at(i + di, j + dj).r - bg.r) / (235.0 - bg.r));
          worst_hidden = std::max(worst_hidden, channel_diff(hidden.image.at(i + di, j + dj), bg));
        }
      EXPECT_GE(cover, 0.65) << "r = " << r << " mm, z = " << z << " mm";
      EXPECT_LE(worst_hidden, 3) << "r = " << r << " mm, z = " << z << " mm";
    }
  o.hidden_outlines = {"no_such_region"};
  EXPECT_THROW(renderer().flux_density(m, f.psi, f.B, o), std::invalid_argument);
}
}  // namespace
