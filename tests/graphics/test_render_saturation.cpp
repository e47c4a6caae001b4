// Saturation map of a known field (issue 5): iron coloured by |B| / B_knee, the part above the
// knee red and hatched and bounded where the analytic knee contour lies, non-iron grey, the
// maximum found at its analytic location and marked.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include <vca/common/units.hpp>
#include <vca/render/colormap.hpp>
#include <vca/render/plot.hpp>

#include "render_test_util.hpp"

namespace {

using namespace vca::render;
using vca::render::test::box_field;
using vca::render::test::channel_diff;
using vca::render::test::luma;
using vca::common::units::mm;

class RenderSaturation : public vca::render::test::RendererTest {};

// |B| = 2 T - 2000 T/m^2 ((r - 10 mm)^2 + (z - 20 mm)^2): quadratic (exact in P2), unique
// maximum 2 T at the node (10, 20) mm. Knee 1.5 T: |B| > knee inside the circle of radius
// sqrt(0.5 / 2000) m = 15.81 mm around it.
double paraboloid(double r, double z) {
  return 2.0 - 2000.0 * ((r - 10 * mm) * (r - 10 * mm) + (z - 20 * mm) * (z - 20 * mm));
}

struct Case {
  vca::render::test::BoxField f;
  std::vector<RegionSaturation> sat;
};

// Regions: iron for r < 20 mm, a non-iron Normal region (coil) for 20..30 mm, Background air.
Case make_case() {
  Case c{box_field(2, [](double r, double) { return 0.5 * r * r; }, paraboloid), {}};
  auto& m = c.f.mesh;
  m.regions = {{"core", "steel", vca::mesh::RegionKind::Normal},
               {"coil", "copper", vca::mesh::RegionKind::Normal},
               {"air", "air", vca::mesh::RegionKind::Background}};
  for (std::size_t t = 0; t < m.num_triangles(); ++t) {
    const double r = m.centroid(t).x();
    m.tri_region[t] = r < 20 * mm ? 0 : r < 30 * mm ? 1 : 2;
  }
  c.sat = {{true, 1.5}, {false, 1.5}, {false, 1.5}};
  return c;
}

bool saturated_colour(Rgb8 c) {
  // Red fill (214, 39, 40) or the black hatch over it (alpha 235).
  return (c.r > 150 && c.g < 90 && c.b < 90) || (c.r < 60 && c.g < 40 && c.b < 40);
}

TEST_F(RenderSaturation, MaximumKneeRegionAndColours) {
  const Case c = make_case();
  PlotOptions o;
  o.width = 800;
  o.height = 600;
  o.window = vca::mesh::Box{0, 40 * mm, 0, 30 * mm};
  const auto img = renderer().saturation(c.f.mesh, c.f.psi, c.f.B, c.sat, o);
  vca::render::test::save_if_asked(img.image, "test_saturation");
  const PlotFrame& fr = img.frame;
  // The maximum: the node (10, 20) mm with 2 T, ratio 2 / 1.5.
  EXPECT_TRUE(img.any_iron);
  EXPECT_NEAR(img.max_B, 2.0, 1e-12);
  EXPECT_NEAR(img.max_ratio, 2.0 / 1.5, 1e-12);
  EXPECT_NEAR(img.max_at.x(), 10 * mm, 1e-15);
  EXPECT_NEAR(img.max_at.y(), 20 * mm, 1e-15);
  EXPECT_EQ(img.max_region, 0);
  EXPECT_TRUE(img.saturated);
  EXPECT_TRUE(img.max_in_view);
  EXPECT_DOUBLE_EQ(fr.cbar_lo, 0.0);
  EXPECT_DOUBLE_EQ(fr.cbar_hi, 1.0);

  const auto& box = img.label_box;
  const double mx = fr.x_of(10 * mm), my = fr.y_of(20 * mm), rad = img.marker_radius;
  // The leader line runs from the marker to the nearest point of the label box.
  const double lx = std::clamp(mx, box[0], box[2]), ly = std::clamp(my, box[1], box[3]);
  auto near_marker_or_label = [&](int i, int j) {
    const double x = i + 0.5, y = j + 0.5;
    const double L2 = (lx - mx) * (lx - mx) + (ly - my) * (ly - my);
    const double t = L2 > 0 ? std::clamp(((x - mx) * (lx - mx) + (y - my) * (ly - my)) / L2, 0.0, 1.0) : 0.0;
    const double d_leader = std::hypot(x - (mx + t * (lx - mx)), y - (my + t * (ly - my)));
    return std::hypot(x - mx, y - my) < 2.5 * rad || d_leader < 5 ||
           (x > box[0] - 4 && x < box[2] + 4 && y > box[1] - 4 && y < box[3] + 4);
  };
  // Every iron pixel: below the knee (>= 3 px from the knee circle) viridis(|B| / knee) within 3
  // (as for the flux-density map); above it red or hatch black. Non-iron regions flat grey.
  const double R_knee = std::sqrt(0.5 / 2000.0);
  int below = 0, above = 0, hatch = 0, grey = 0, worst_iron = 0;
  for (int j = static_cast<int>(fr.y0) + 4; j < fr.y1 - 4; j += 3)
    for (int i = static_cast<int>(fr.x0) + 4; i < fr.x1 - 4; i += 3) {
      if (near_marker_or_label(i, j)) continue;
      const double r = fr.r_of(i + 0.5), z = fr.z_of(j + 0.5);
      const double d_px = (std::hypot(r - 10 * mm, z - 20 * mm) - R_knee) * fr.px_per_m;
      const double d_iface = std::min(std::abs(r - 20 * mm), std::abs(r - 30 * mm)) * fr.px_per_m;
      if (d_iface < 3) continue;  // region outlines
      const Rgb8 px = img.image.at(i, j);
      if (r > 20 * mm) {
        const std::uint8_t g = r < 30 * mm ? 208 : 246;
        EXPECT_EQ(px, (Rgb8{g, g, g})) << "non-iron at r = " << r / mm << " mm";
        ++grey;
      } else if (d_px > 3) {
        const int d = channel_diff(px, viridis(paraboloid(r, z) / 1.5));
        EXPECT_LE(d, 3) << "iron at " << r / mm << ", " << z / mm;
        worst_iron = std::max(worst_iron, d);
        ++below;
      } else if (d_px < -3) {
        EXPECT_TRUE(saturated_colour(px)) << "saturated iron at " << r / mm << ", " << z / mm;
        ++above;
        hatch += px.r < 60;
      }
    }
  EXPECT_GT(below, 500);
  EXPECT_GT(above, 500);
  EXPECT_GT(grey, 500);
  // Hatching: 2 of every 8 diagonals are black at this image height (< 900 px).
  EXPECT_GT(hatch, above / 10);
  EXPECT_LT(hatch, above / 2);

  // The knee contour along the row z = 6 mm: saturation begins at r = 10 mm - sqrt(R^2 - 14^2 mm^2).
  const int j = static_cast<int>(fr.y_of(6 * mm));
  const double r_edge = 10 * mm - std::sqrt(R_knee * R_knee - 14 * mm * 14 * mm);
  int first = -1;
  for (int i = static_cast<int>(fr.x0) + 4; i < fr.x1; ++i) {
    const Rgb8 px = img.image.at(i, j);
    if (saturated_colour(px) || luma(px) < 60) {
      first = i;
      break;
    }
  }
  ASSERT_GE(first, 0);
  EXPECT_NEAR(first + 0.5, fr.x_of(r_edge), 2.5);  // the black knee line, width ~1.3 px
  RecordProperty("knee_edge_offset_px", std::to_string(first + 0.5 - fr.x_of(r_edge)));
  RecordProperty("worst_iron_channel_diff", worst_iron);

  // Marker: the cross is black at the maximum's pixel; the label box is light with dark text.
  EXPECT_LT(luma(img.image.at(static_cast<int>(mx), static_cast<int>(my))), 80);
  int light = 0, dark = 0;
  for (int y = static_cast<int>(box[1]) + 2; y < box[3] - 2; ++y)
    for (int x = static_cast<int>(box[0]) + 2; x < box[2] - 2; ++x) {
      const double l = luma(img.image.at(x, y));
      light += l > 230;
      dark += l < 100;
    }
  EXPECT_GT(light, dark);
  EXPECT_GT(dark, 50);
}

// The same map from |B| given per element node (here continuous, so the same answer).
TEST_F(RenderSaturation, ElementFieldGivesTheSameMaximum) {
  const Case c = make_case();
  const auto& m = c.f.mesh;
  std::vector<double> elem(m.num_triangles() * 6);
  for (std::size_t t = 0; t < m.num_triangles(); ++t) {
    const auto id = m.tri6(t);
    for (int k = 0; k < 6; ++k) elem[6 * t + k] = c.f.B[static_cast<std::size_t>(id[k])];
  }
  PlotOptions o;
  o.width = 640;
  o.height = 480;
  o.window = vca::mesh::Box{0, 40 * mm, 0, 30 * mm};
  const auto a = renderer().saturation(m, c.f.psi, c.f.B, c.sat, o);
  const auto b = renderer().saturation(m, c.f.psi, ElementField{elem}, c.sat, o);
  EXPECT_DOUBLE_EQ(b.max_B, a.max_B);
  EXPECT_DOUBLE_EQ(b.max_ratio, a.max_ratio);
  EXPECT_EQ(b.max_at, a.max_at);
  int differing = 0;
  for (int y = 0; y < a.image.height; ++y)
    for (int x = 0; x < a.image.width; ++x) differing += channel_diff(a.image.at(x, y), b.image.at(x, y)) > 2;
  EXPECT_LT(differing, a.image.width * a.image.height / 1000);  // float barycentrics vs. shared points
}

TEST_F(RenderSaturation, BelowTheKneeNothingIsMarkedSaturated) {
  Case c = make_case();
  c.sat[0].knee = 2.5;  // max ratio 0.8
  PlotOptions o;
  o.width = 640;
  o.height = 480;
  o.window = vca::mesh::Box{0, 40 * mm, 0, 30 * mm};
  const auto img = renderer().saturation(c.f.mesh, c.f.psi, c.f.B, c.sat, o);
  EXPECT_FALSE(img.saturated);
  EXPECT_NEAR(img.max_ratio, 0.8, 1e-12);
  const PlotFrame& fr = img.frame;
  int red = 0;
  for (int j = static_cast<int>(fr.y0) + 2; j < fr.y1 - 2; ++j)
    for (int i = static_cast<int>(fr.x0) + 2; i < fr.x1 - 2; ++i) {
      const Rgb8 px = img.image.at(i, j);
      red += px.r > 150 && px.g < 90 && px.b < 90;
    }
  EXPECT_EQ(red, 0);
}

// Optional thin flux lines on the saturation map: psi = r^2 / 2, lines at r_k = sqrt(2 psi_k),
// visible as grey pixels in the (near-white) air region.
TEST_F(RenderSaturation, OptionalFluxLinesAtTheirRadii) {
  const Case c = make_case();
  PlotOptions o;
  o.width = 800;
  o.height = 600;
  o.window = vca::mesh::Box{0, 40 * mm, 0, 30 * mm};
  o.flux_per_line = 2 * 3.141592653589793 * 0.5 * (32 * mm) * (32 * mm);  // one line: r = 32 mm
  o.flux_lines_on_saturation = true;
  const auto with = renderer().saturation(c.f.mesh, c.f.psi, c.f.B, c.sat, o);
  const PlotFrame& fr = with.frame;
  const int j = static_cast<int>(fr.y_of(5 * mm));
  double wsum = 0, xsum = 0;
  for (int i = static_cast<int>(fr.x_of(31 * mm)); i < fr.x_of(33 * mm); ++i) {
    const double w = 246 - luma(with.image.at(i, j));
    if (w > 20) wsum += w, xsum += w * (i + 0.5);
  }
  ASSERT_GT(wsum, 0);
  EXPECT_NEAR(xsum / wsum, fr.x_of(32 * mm), 1.0);
  o.flux_lines_on_saturation = false;
  const auto without = renderer().saturation(c.f.mesh, c.f.psi, c.f.B, c.sat, o);
  EXPECT_EQ(without.image.at(static_cast<int>(fr.x_of(32 * mm)), j), (Rgb8{246, 246, 246}));
}

TEST_F(RenderSaturation, RegionsFromMaterials) {
  const Case c = make_case();
  std::map<std::string, vca::mesh::MaterialSpec> mats;
  mats["steel"].kind = vca::mesh::MaterialKind::Nonlinear;
  mats["steel"].B_knee = 1.6;
  mats["copper"].mu_r = 1.0;
  const auto s = saturation_regions(c.f.mesh, mats);
  ASSERT_EQ(s.size(), 3u);
  EXPECT_TRUE(s[0].is_iron);
  EXPECT_DOUBLE_EQ(s[0].knee, 1.6);
  EXPECT_FALSE(s[1].is_iron);
  EXPECT_FALSE(s[2].is_iron);  // "air" is not among the materials: not iron
  EXPECT_THROW(renderer().saturation(c.f.mesh, c.f.psi, c.f.B, {s[0]}, PlotOptions{}), std::invalid_argument);
}

}  // namespace
