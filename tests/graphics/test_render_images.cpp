// Flux-density images of known fields (issue 5): colours at pixels of known |B|, the colour-bar
// range and ticks, the image size, flux lines at the analytic contour radii, the mirror image.
// Never whole-image comparisons with stored files; every check is against the analytic field.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <numbers>

#include <unistd.h>

#include <vca/common/error.hpp>
#include <vca/common/parallel.hpp>
#include <vca/common/units.hpp>
#include <vca/render/colormap.hpp>
#include <vca/render/image.hpp>
#include <vca/render/plot.hpp>

#include "render_test_util.hpp"

namespace {

using namespace vca::render;
using vca::render::test::box_field;
using vca::render::test::channel_diff;
using vca::render::test::luma;
using vca::common::units::mm;

class RenderImages : public vca::render::test::RendererTest {};

PlotOptions small(int w = 640, int h = 480) {
  PlotOptions o;
  o.width = w;
  o.height = h;
  o.title = "test: uniform box";
  return o;
}

// A linear |B| ramp [T] (exact in P1, P2 and on every sub-triangle) with psi constant (no
// flux lines) on the box: every interior pixel has a known colour viridis(|B| / B_max).
double ramp(double r, double z) { return 0.2 + 1.0 * z / (30 * mm) + 0.5 * r / (40 * mm); }

// Tolerance 3 per channel: the texture holds the 8-bit table entries (viridis() interpolates the
// same entries), llvmpipe's linear filter weights have 8 bits (<= 1 step), and |B| changes by
// <= 0.002 T across one pixel here (<= 1/3 of a table step of 1/255 of B_max = 2 T).
TEST_F(RenderImages, ColoursAtPixelsOfKnownFluxDensity) {
  for (int order : {1, 2}) {
    const auto f = box_field(order, [](double, double) { return 1e-4; }, ramp);
    PlotOptions o = small();
    o.window = vca::mesh::Box{0, 40 * mm, 0, 30 * mm};
    o.B_max = 2.0;
    const auto img = renderer().flux_density(f.mesh, f.psi, f.B, o);
    const PlotFrame& fr = img.frame;
    EXPECT_TRUE(img.psi_levels.empty());
    EXPECT_DOUBLE_EQ(fr.cbar_hi, 2.0);
    int checked = 0, worst = 0;
    for (int j = static_cast<int>(fr.y0) + 4; j < fr.y1 - 4; j += 7)
      for (int i = static_cast<int>(fr.x0) + 4; i < fr.x1 - 4; i += 7) {
        const double r = fr.r_of(i + 0.5), z = fr.z_of(j + 0.5);
        const Rgb8 want = viridis(ramp(r, z) / 2.0);
        const int d = channel_diff(img.image.at(i, j), want);
        worst = std::max(worst, d);
        EXPECT_LE(d, 3) << "order " << order << " pixel (" << i << ", " << j << ") r = " << r / mm << " mm, z = " << z / mm << " mm";
        ++checked;
      }
    EXPECT_GT(checked, 1000);
    vca::render::test::save_if_asked(img.image, order == 1 ? "test_ramp_p1" : "test_ramp_p2");
    RecordProperty(order == 1 ? "worst_channel_diff_p1" : "worst_channel_diff_p2", worst);
  }
}

// The colour bar runs from 0 (bottom) to the maximum |B| in view (top) by default; each row of it
// shows viridis of its value, tick marks sit at the tick values.
TEST_F(RenderImages, ColourBarRangeTicksAndColours) {
  const auto f = box_field(2, [](double, double) { return 1e-4; }, ramp);
  const auto img = renderer().flux_density(f.mesh, f.psi, f.B, small());
  const PlotFrame& fr = img.frame;
  EXPECT_DOUBLE_EQ(fr.cbar_lo, 0.0);
  EXPECT_NEAR(fr.cbar_hi, ramp(40 * mm, 30 * mm), 1e-12);  // 1.7 T at the corner node
  EXPECT_NEAR(img.B_max_in_view, 1.7, 1e-12);
  ASSERT_GE(fr.cbar_ticks.size(), 3u);
  for (double v : fr.cbar_ticks) EXPECT_TRUE(v >= fr.cbar_lo - 1e-12 && v <= fr.cbar_hi + 1e-12);
  const int xc = static_cast<int>(0.5 * (fr.cbar_x0 + fr.cbar_x1));
  int worst = 0;
  for (int j = static_cast<int>(fr.cbar_y0) + 3; j < fr.cbar_y1 - 3; j += 5) {
    const double v = fr.cbar_lo + (fr.cbar_y1 - (j + 0.5)) / (fr.cbar_y1 - fr.cbar_y0) * (fr.cbar_hi - fr.cbar_lo);
    const int d = channel_diff(img.image.at(xc, j), viridis(v / fr.cbar_hi));
    EXPECT_LE(d, 3) << "row " << j << " value " << v;
    worst = std::max(worst, d);
  }
  RecordProperty("worst_channel_diff_colour_bar", worst);
  // Tick marks (dark) just right of the bar at each tick, none halfway between ticks.
  const int xt = static_cast<int>(fr.cbar_x1 + 2);
  for (std::size_t k = 0; k < fr.cbar_ticks.size(); ++k) {
    const int y = static_cast<int>(std::floor(fr.cbar_y_of(fr.cbar_ticks[k])));
    EXPECT_LT(std::min(luma(img.image.at(xt, y)), luma(img.image.at(xt, y - 1))), 128) << "tick " << fr.cbar_ticks[k];
    if (k + 1 < fr.cbar_ticks.size()) {
      const int ym = static_cast<int>(0.5 * (fr.cbar_y_of(fr.cbar_ticks[k]) + fr.cbar_y_of(fr.cbar_ticks[k + 1])));
      EXPECT_GT(luma(img.image.at(xt, ym)), 250) << "between ticks";
    }
  }
}

// Uniform B_z = B0: psi = B0 r^2 / 2 (in P2 exactly), |B| = B0. Flux lines psi_k = k dpsi are the
// vertical lines r_k = sqrt(2 psi_k / B0). Dark-pixel runs along three rows must sit at x(r_k):
// within 1 px (centre of an anti-aliased line) plus, for P1, the interpolation shift
// h^2 / (8 r_k) of r^2/2 on elements of r-extent h = 2 mm.
TEST_F(RenderImages, FluxLinesAtAnalyticContourRadii) {
  const double B0 = 1.0;
  for (int order : {2, 1}) {
    double worst = 0;
    const auto f = box_field(order, [&](double r, double) { return 0.5 * B0 * r * r; }, [&](double, double) { return B0; });
    PlotOptions o = small(800, 600);
    o.window = vca::mesh::Box{0, 40 * mm, 0, 30 * mm};
    o.flux_lines = 12;
    const auto img = renderer().flux_density(f.mesh, f.psi, f.B, o);
    vca::render::test::save_if_asked(img.image, order == 1 ? "test_flux_lines_p1" : "test_flux_lines_p2");
    const PlotFrame& fr = img.frame;
    ASSERT_GT(img.dpsi, 0);
    // 2 pi dpsi is a 1-2-5 multiple of a power of ten [Wb].
    const double flux = 2 * std::numbers::pi * img.dpsi;
    const double m = flux / std::pow(10.0, std::floor(std::log10(flux) + 1e-12));
    EXPECT_TRUE(std::abs(m - 1) < 1e-9 || std::abs(m - 2) < 1e-9 || std::abs(m - 5) < 1e-9) << m;
    std::vector<double> x_expect;
    for (double p : img.psi_levels) {
      EXPECT_GT(p, 0.0);  // psi = 0 (the axis itself) is not drawn as a line
      x_expect.push_back(fr.x_of(std::sqrt(2 * p / B0)));
    }
    ASSERT_GE(x_expect.size(), 8u);
    const double bg = luma(viridis(1.0));
    for (double z_row : {5 * mm, 15 * mm, 25 * mm}) {
      const int j = static_cast<int>(fr.y_of(z_row));
      std::vector<double> centres;
      double wsum = 0, xsum = 0;
      for (int i = static_cast<int>(fr.x0) + 3; i < fr.x1 - 3; ++i) {
        const double w = bg - luma(img.image.at(i, j));
        if (w > 0.15 * bg) {
          wsum += w, xsum += w * (i + 0.5);
        } else if (wsum > 0) {
          centres.push_back(xsum / wsum);
          wsum = xsum = 0;
        }
      }
      std::vector<double> inside;
      for (double x : x_expect)
        if (x > fr.x0 + 4 && x < fr.x1 - 4) inside.push_back(x);
      ASSERT_EQ(centres.size(), inside.size()) << "order " << order << ": one dark run per flux line at z = " << z_row / mm << " mm";
      for (std::size_t k = 0; k < inside.size(); ++k) {
        const double rk = fr.r_of(inside[k]);
        const double tol = 1.0 + (order == 1 ? (2 * mm) * (2 * mm) / (8 * rk) * fr.px_per_m : 0.0);
        EXPECT_NEAR(centres[k], inside[k], tol) << "order " << order << " line " << k << " r = " << rk / mm << " mm";
        worst = std::max(worst, std::abs(centres[k] - inside[k]));
      }
    }
    RecordProperty(order == 1 ? "worst_line_offset_px_p1" : "worst_line_offset_px_p2", std::to_string(worst));
  }
}

// Image size as asked, the plot inside it at equal scale in r and z, and the PNG file holds
// exactly the rendered pixels (lossless) at that size.
TEST_F(RenderImages, ImageSizeFrameAndPngRoundTrip) {
  const auto f = box_field(2, [](double r, double) { return 0.5 * r * r; }, ramp);
  for (auto [w, h] : {std::pair{640, 480}, std::pair{1000, 300}, std::pair{300, 700}}) {
    const auto img = renderer().flux_density(f.mesh, f.psi, f.B, small(w, h));
    ASSERT_EQ(img.image.width, w);
    ASSERT_EQ(img.image.height, h);
    ASSERT_EQ(img.image.rgba.size(), static_cast<std::size_t>(w) * h * 4);
    const PlotFrame& fr = img.frame;
    EXPECT_GE(fr.x0, 0);
    EXPECT_GE(fr.y0, 0);
    EXPECT_LE(fr.cbar_x1, w);
    EXPECT_LE(fr.y1, h);
    EXPECT_NEAR((fr.x1 - fr.x0) / (fr.window.r1 - fr.window.r0), fr.px_per_m, 1e-9 * fr.px_per_m);
    EXPECT_NEAR((fr.y1 - fr.y0) / (fr.window.z1 - fr.window.z0), fr.px_per_m, 1e-9 * fr.px_per_m);
    const auto path = std::filesystem::temp_directory_path() /
                      ("vca_test_render_" + std::to_string(::getpid()) + "_" + std::to_string(w) + ".png");
    write_png(img.image, path);
    const Image back = read_png(path);
    std::filesystem::remove(path);
    ASSERT_EQ(back.width, w);
    ASSERT_EQ(back.height, h);
    int differing = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) differing += !(back.at(x, y) == img.image.at(x, y));
    EXPECT_EQ(differing, 0);
  }
}

// Full r-z plane: the left half is the mirror image of the right half about the axis.
TEST_F(RenderImages, MirrorViewIsSymmetricAboutTheAxis) {
  const auto f = box_field(2, [](double, double) { return 1e-4; }, ramp);
  PlotOptions o = small(800, 500);
  o.mirror = true;
  o.window = vca::mesh::Box{-40 * mm, 40 * mm, 0, 30 * mm};
  const auto img = renderer().flux_density(f.mesh, f.psi, f.B, o);
  const PlotFrame& fr = img.frame;
  const double axis = fr.x_of(0.0);
  EXPECT_NEAR(axis, 0.5 * (fr.x0 + fr.x1), 1e-9);
  int checked = 0, worst = 0;
  for (int j = static_cast<int>(fr.y0) + 4; j < fr.y1 - 4; j += 9)
    for (int i = static_cast<int>(axis) + 6; i < fr.x1 - 4; i += 9) {
      const int im = static_cast<int>(std::floor(2 * axis - (i + 0.5)));  // pixel whose centre mirrors i's
      const int d = channel_diff(img.image.at(i, j), img.image.at(im, j));
      EXPECT_LE(d, 4) << i << "," << j;
      worst = std::max(worst, d);
      ++checked;
    }
  EXPECT_GT(checked, 500);
  RecordProperty("worst_channel_diff_mirror", worst);
}

TEST_F(RenderImages, TitleAndLabelsAreRealText) {
  const auto f = box_field(2, [](double r, double) { return 0.5 * r * r; }, ramp);
  PlotOptions o = small();
  auto dark_in = [](const Image& im, int y0, int y1) {
    int n = 0;
    for (int y = y0; y < y1; ++y)
      for (int x = 0; x < im.width; ++x) n += luma(im.at(x, y)) < 150;
    return n;
  };
  const auto with = renderer().flux_density(f.mesh, f.psi, f.B, o);
  o.title.clear();
  const auto without = renderer().flux_density(f.mesh, f.psi, f.B, o);
  const int title_rows = static_cast<int>(with.frame.y0 * 0.45);
  EXPECT_GT(dark_in(with.image, 0, title_rows), 100);  // the glyphs of the title
  // Tick labels under the plot (between the tick marks and the axis label).
  const int y_lab = static_cast<int>(with.frame.y1) + 6;
  EXPECT_GT(dark_in(with.image, y_lab, std::min(with.image.height, y_lab + 20)), 20);
  // Without a title only the subtitle is left above the plot.
  const int above = static_cast<int>(with.frame.y0) - 2;
  EXPECT_GT(dark_in(with.image, 0, above), dark_in(without.image, 0, above) + 100);
}

TEST_F(RenderImages, SameInputSamePixels) {
  const auto f = box_field(2, [](double r, double) { return 0.5 * r * r; }, ramp);
  const auto a = renderer().flux_density(f.mesh, f.psi, f.B, small());
  const auto b = renderer().flux_density(f.mesh, f.psi, f.B, small());
  EXPECT_EQ(std::memcmp(a.image.rgba.data(), b.image.rgba.data(), a.image.rgba.size()), 0);
}

// One Renderer per thread (a parallel sweep): two threads create contexts and render at the
// same time, each result equal to the single-threaded one.
TEST(RenderThreads, OneRendererPerThread) {
  const auto f = box_field(2, [](double r, double) { return 0.5 * r * r; }, ramp);
  const auto ref = render_flux_density(f.mesh, f.psi, f.B, small());
  std::vector<Image> got(4);
  vca::common::parallel_for(got.size(), [&](std::size_t k) { got[k] = render_flux_density(f.mesh, f.psi, f.B, small()).image; }, 2);
  for (const auto& g : got) EXPECT_EQ(std::memcmp(g.rgba.data(), ref.image.rgba.data(), g.rgba.size()), 0);
}

// The automatic window shows the Normal regions (here a core in a Background box) with margin
// and stays inside the mesh.
TEST_F(RenderImages, AutomaticWindowFramesTheModel) {
  auto f = box_field(2, [](double r, double) { return 0.5 * r * r; }, ramp);
  f.mesh.regions[0].kind = vca::mesh::RegionKind::Background;
  f.mesh.regions.push_back({"core", "steel", vca::mesh::RegionKind::Normal});
  for (std::size_t t = 0; t < f.mesh.num_triangles(); ++t) {
    const auto c = f.mesh.centroid(t);
    if (c.x() < 10 * mm && c.y() > 10 * mm && c.y() < 20 * mm) f.mesh.tri_region[t] = 1;
  }
  const auto img = renderer().flux_density(f.mesh, f.psi, f.B, small());
  const auto& w = img.frame.window;
  EXPECT_DOUBLE_EQ(w.r0, 0.0);
  EXPECT_GE(w.r1, 10 * mm);
  EXPECT_LE(w.z0, 10 * mm - 0.5 * mm);
  EXPECT_GE(w.z1, 20 * mm + 0.5 * mm);
  EXPECT_LE(w.r1, 40 * mm + 1e-12);
  EXPECT_GE(w.z0, -1e-12);
  EXPECT_LE(w.z1, 30 * mm + 1e-12);
}

// |B| given per element node may jump across a region interface: with iron (r < 20 mm) at
// 1.5 x the ramp and air at the ramp, pixels up to 2 px from the interface show each side's own
// value, as they would not with a nodal field (which blends the jump over one element).
TEST_F(RenderImages, ElementFieldKeepsTheJumpAtAnInterface) {
  auto f = box_field(2, [](double, double) { return 1e-4; }, ramp);
  f.mesh.regions.push_back({"iron", "steel", vca::mesh::RegionKind::Normal});
  for (std::size_t t = 0; t < f.mesh.num_triangles(); ++t)
    if (f.mesh.centroid(t).x() < 20 * mm) f.mesh.tri_region[t] = 1;
  std::vector<double> elem(f.mesh.num_triangles() * 6);
  for (std::size_t t = 0; t < f.mesh.num_triangles(); ++t) {
    const auto id = f.mesh.tri6(t);
    const double factor = f.mesh.tri_region[t] == 1 ? 1.5 : 1.0;
    for (int k = 0; k < 6; ++k) elem[6 * t + k] = factor * ramp(f.mesh.nodes[id[k]].x(), f.mesh.nodes[id[k]].y());
  }
  PlotOptions o = small();
  o.window = vca::mesh::Box{0, 40 * mm, 0, 30 * mm};
  o.B_max = 3.0;
  const auto img = renderer().flux_density(f.mesh, f.psi, ElementField{elem}, o);
  const PlotFrame& fr = img.frame;
  EXPECT_NEAR(img.B_max_in_view, 1.5 * ramp(20 * mm, 30 * mm), 1e-12);
  const double xi = fr.x_of(20 * mm);
  int checked = 0;
  for (double z : {5 * mm, 15 * mm, 25 * mm}) {
    const int j = static_cast<int>(fr.y_of(z));
    for (int side : {-1, +1}) {
      const int i = static_cast<int>(std::floor(xi + side * 3.0));  // 2.5..3.5 px off, clear of the outline
      const double r = fr.r_of(i + 0.5), zc = fr.z_of(j + 0.5);
      const Rgb8 want = viridis((side < 0 ? 1.5 : 1.0) * ramp(r, zc) / 3.0);
      EXPECT_LE(channel_diff(img.image.at(i, j), want), 3) << "side " << side << " z = " << z / mm;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 6);
  std::vector<double> bad(elem.begin(), elem.end() - 1);
  EXPECT_THROW(renderer().flux_density(f.mesh, f.psi, ElementField{bad}, o), std::invalid_argument);
}

// The open-boundary shell carries the mapped field: it is neither drawn nor part of B_max.
TEST_F(RenderImages, ShellIsNotDrawn) {
  auto f = box_field(2, [](double, double) { return 1e-4; }, ramp);
  f.mesh.regions.push_back({"shell", "air", vca::mesh::RegionKind::Shell});
  for (std::size_t t = 0; t < f.mesh.num_triangles(); ++t)
    if (f.mesh.centroid(t).x() > 30 * mm) f.mesh.tri_region[t] = 1;
  for (std::size_t i = 0; i < f.mesh.nodes.size(); ++i)
    if (f.mesh.nodes[i].x() > 30.5 * mm) f.B[i] = 100.0;
  PlotOptions o = small();
  o.window = vca::mesh::Box{0, 40 * mm, 0, 30 * mm};
  const auto img = renderer().flux_density(f.mesh, f.psi, f.B, o);
  EXPECT_NEAR(img.B_max_in_view, ramp(30 * mm, 30 * mm), 1e-12);
  const PlotFrame& fr = img.frame;
  const int i = static_cast<int>(fr.x_of(35 * mm)), j = static_cast<int>(fr.y_of(15 * mm));
  EXPECT_EQ(img.image.at(i, j), (Rgb8{255, 255, 255}));
}

TEST_F(RenderImages, RejectsBadInput) {
  const auto f = box_field(2, [](double r, double) { return 0.5 * r * r; }, ramp);
  std::vector<double> short_B(f.B.begin(), f.B.end() - 1);
  EXPECT_THROW(renderer().flux_density(f.mesh, f.psi, short_B, small()), std::invalid_argument);
  std::vector<double> nan_B = f.B;
  nan_B[3] = std::nan("");
  EXPECT_THROW(renderer().flux_density(f.mesh, f.psi, nan_B, small()), std::invalid_argument);
  // Options a user chose (image size, window, flux per line) are input errors (exit 2 in the
  // app); inconsistent fields are the program's fault (std::invalid_argument, exit 4).
  EXPECT_THROW(renderer().flux_density(f.mesh, f.psi, f.B, small(10, 10)), vca::common::InputError);
  PlotOptions o = small();
  o.window = vca::mesh::Box{0, 0, 0, 1};
  EXPECT_THROW(renderer().flux_density(f.mesh, f.psi, f.B, o), vca::common::InputError);
  o = small();
  o.flux_per_line = -1;
  EXPECT_THROW(renderer().flux_density(f.mesh, f.psi, f.B, o), vca::common::InputError);
}

// The user-option errors, one by one: each a vca::InputError whose message names the problem,
// also through view_window() and saturation().
TEST_F(RenderImages, UserOptionErrorsAreInputErrors) {
  const auto f = box_field(2, [](double r, double) { return 0.5 * r * r; }, ramp);
  auto message = [&](const PlotOptions& o) -> std::string {
    try {
      renderer().flux_density(f.mesh, f.psi, f.B, o);
    } catch (const vca::common::InputError& e) {
      return e.what();
    }
    return "no InputError";
  };
  // The smallest size is a thumbnail without text (issue 13: size_px = [64, 64] is documented):
  // the field fills the image left of the colour bar.
  {
    const auto img = renderer().flux_density(f.mesh, f.psi, f.B, small(64, 64));
    EXPECT_EQ(img.image.width, 64);
    EXPECT_EQ(img.image.height, 64);
    EXPECT_GT(img.frame.x1 - img.frame.x0, 20.0);
    EXPECT_GT(img.frame.cbar_x0, img.frame.x1);
  }
  EXPECT_NE(message(small(9000, 480)).find("outside 64..8192"), std::string::npos);
  PlotOptions o = small();
  o.B_max = 0.0;
  EXPECT_NE(message(o).find("B_max must be positive"), std::string::npos);
  EXPECT_THROW(renderer().view_window(f.mesh, o), vca::common::InputError);
  o = small();
  o.flux_per_line = 1e-12;  // millions of lines in view
  EXPECT_NE(message(o).find("more than 2000 flux lines"), std::string::npos);
  o = small();
  o.flux_per_line.reset();
  o.flux_lines = 0;
  EXPECT_NE(message(o).find("flux_lines must be at least 1"), std::string::npos);
  o = small();
  o.subdivision = 3;
  EXPECT_NE(message(o).find("subdivision 3"), std::string::npos);
  o = small();
  o.window = vca::mesh::Box{0, 1, 1, 1};
  EXPECT_THROW(renderer().view_window(f.mesh, o), vca::common::InputError);
}

}  // namespace
