// The saturation map: iron coloured by |B| / B_knee, the part above the knee red and hatched,
// the knee contour, the maximum marked and labelled (docs/theory.md section 4).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>

#include <vca/common/units.hpp>
#include <vca/render/colormap.hpp>

#include "plot_common.hpp"
#include "plots.hpp"

namespace vca::render::detail {

namespace {

constexpr Rgba kSaturated{214, 39, 40, 255};   // red: above the knee
constexpr Rgba kHatch{0, 0, 0, 235};
constexpr Rgba kNonIron{208, 208, 208, 255};   // magnet, coil, other non-iron regions
constexpr Rgba kAir{246, 246, 246, 255};       // background air and shell

// Segment of {f = c} in a triangle with linear f, if the level cuts it (same rule as
// contour_segments: above means f > c).
std::optional<Segment> level_segment(const std::array<mesh::Point, 3>& p, const std::array<double, 3>& f, double c) {
  std::array<mesh::Point, 2> q;
  int n = 0;
  for (int i = 0; i < 3 && n < 2; ++i) {
    const int j = (i + 1) % 3;
    if ((f[i] > c) != (f[j] > c)) {
      const double t = (c - f[i]) / (f[j] - f[i]);
      q[n++] = p[i] + t * (p[j] - p[i]);
    }
  }
  if (n < 2) return std::nullopt;
  return Segment{q[0], q[1]};
}

void push_xy(std::vector<float>& xy, const PlotFrame& f, const mesh::Point& p) {
  xy.push_back(static_cast<float>(f.x_of(p.x())));
  xy.push_back(static_cast<float>(f.y_of(p.y())));
}

}  // namespace

SaturationImage draw_saturation(Resources& res, const mesh::TriMesh& mesh, std::span<const double> psi,
                                const BSource& B, const std::vector<RegionSaturation>& regions,
                                const PlotOptions& opt) {
  PhaseTimer lap("saturation");
  check_field(mesh, psi, "psi");
  if (regions.size() != mesh.regions.size())
    throw std::invalid_argument(fmt::format("render: {} saturation entries for {} mesh regions", regions.size(),
                                            mesh.regions.size()));
  for (std::size_t r = 0; r < regions.size(); ++r)
    if (regions[r].is_iron && !(regions[r].knee > 0))
      throw std::invalid_argument(fmt::format("render: knee of region '{}' must be positive", mesh.regions[r].name));
  const EdgeTable edges = build_edges(mesh);
  auto iron = [&](std::size_t t) { return regions[static_cast<std::size_t>(mesh.tri_region[t])].is_iron; };
  auto knee = [&](std::size_t t) { return regions[static_cast<std::size_t>(mesh.tri_region[t])].knee; };

  SaturationImage out;
  // Maximum of |B| / B_knee over the nodes of iron triangles (ties: first one met).
  for (std::size_t t = 0; t < mesh.num_triangles(); ++t) {
    if (!iron(t)) continue;
    out.any_iron = true;
    const int n = mesh.order == 2 ? 6 : 3;
    for (int k = 0; k < n; ++k) {
      const int id = k < 3 ? mesh.tri[t][k] : mesh.tri_mid[t][k - 3];
      const double Bk = B.node_value(mesh, t, k);
      const double ratio = Bk / knee(t);
      if (ratio > out.max_ratio || out.max_region < 0) {
        out.max_ratio = ratio;
        out.max_B = Bk;
        out.max_at = mesh.nodes[id];
        out.max_region = mesh.tri_region[t];
      }
    }
  }
  out.saturated = out.max_ratio > 1.0;

  LayoutSpec spec = layout_spec(mesh, opt);
  spec.cbar_top_box = true;
  spec.cbar_labels = {"0.0", "0.2", "1.0", "> 1"};
  Layout L = compute_layout(spec, res.regular);
  PlotFrame& f = L.frame;
  f.cbar_lo = 0;
  f.cbar_hi = 1;
  const TickSet cticks = nice_ticks(0, 1, std::max(3, std::min(5, static_cast<int>((f.cbar_y1 - f.cbar_y0) / (3 * L.s)))));
  f.cbar_ticks = cticks.values;

  const std::vector<char> vis = visible_triangles(mesh, f.window, opt.mirror);
  const std::vector<int> level = subdivision_levels(mesh, vis, f.px_per_m, opt.subdivision);
  const Tessellation tess = tessellate(mesh, edges, B.tess_fields(psi), level, B.is_element());
  lap("layout+tessellate");

  // Iron sub-triangles with their own ratio values (the knee can differ between regions, so
  // values are per sub-triangle vertex), the clipped parts above the knee, the knee contour.
  std::vector<float> iron_xyt, air_xy, other_xy, above_xy;
  std::vector<Segment> knee_line;
  for (std::size_t s = 0; s < tess.tri.size(); ++s) {
    const auto t = static_cast<std::size_t>(tess.parent[s]);
    const auto& tr = tess.tri[s];
    const std::array<mesh::Point, 3> p = {tess.points[tr[0]], tess.points[tr[1]], tess.points[tr[2]]};
    if (!iron(t)) {
      const auto kind = mesh.regions[static_cast<std::size_t>(mesh.tri_region[t])].kind;
      auto& dst = kind == mesh::RegionKind::Normal ? other_xy : air_xy;
      for (const auto& q : p) push_xy(dst, f, q);
      continue;
    }
    std::array<double, 3> ratio{};
    for (int k = 0; k < 3; ++k) ratio[k] = B.at(mesh, tess, s, k) / knee(t);
    for (int k = 0; k < 3; ++k) {
      push_xy(iron_xyt, f, p[k]);
      iron_xyt.push_back(static_cast<float>(std::clamp(ratio[k], 0.0, 1.0)));
    }
    if (std::max({ratio[0], ratio[1], ratio[2]}) > 1.0) {
      const auto poly = clip_above(p, ratio, 1.0);
      for (std::size_t q = 1; q + 1 < poly.size(); ++q) {
        push_xy(above_xy, f, poly[0]);
        push_xy(above_xy, f, poly[q]);
        push_xy(above_xy, f, poly[q + 1]);
      }
      if (auto seg = level_segment(p, ratio, 1.0)) knee_line.push_back(*seg);
    }
  }
  const std::vector<float> outline_xy = pixel_segments(outline_segments(mesh, edges, vis, opt), f);
  const std::vector<float> knee_xy = pixel_segments(knee_line, f);
  std::vector<float> flux_xy;
  if (opt.flux_lines_on_saturation) {
    double lo = 1e300, hi = -1e300;
    for (double v : tess.values[0]) lo = std::min(lo, v), hi = std::max(hi, v);
    double dpsi = 0;
    std::vector<Segment> all;
    for (auto& segs : contour_segments(tess, 0, flux_levels(lo, hi, opt, dpsi))) all.insert(all.end(), segs.begin(), segs.end());
    flux_xy = pixel_segments(all, f);
  }
  const int hatch_period = opt.height >= 900 ? 16 : 8;
  const int hatch_width = opt.height >= 900 ? 3 : 2;

  // Marker and label of the maximum (right half-plane).
  out.max_in_view = out.any_iron && f.window.contains(out.max_at);
  const double mx = f.x_of(out.max_at.x()), my = f.y_of(out.max_at.y());
  const std::vector<std::string> label = {
      fmt::format("max |B| = {:.2f} T", out.max_B), fmt::format("= {:.2f} × B_knee", out.max_ratio),
      fmt::format("at r = {:.1f} mm, z = {:.1f} mm", out.max_at.x() / common::units::mm, out.max_at.y() / common::units::mm)};
  const double lpx = L.tick_px;
  double text_w = 0;
  for (const auto& l : label) text_w = std::max(text_w, res.regular.width(l, lpx));
  const double box_w = text_w + 0.8 * L.s;
  const double box_h = 3 * 1.25 * lpx + 0.5 * L.s;
  const double marker_r = 0.45 * L.s;
  // Label box up and right of the marker, else left, else below; inside the plot if it fits,
  // otherwise inside the image.
  const double off = 1.4 * L.s;
  double bx = mx + off, by = my - off - box_h;
  const double xmax = (box_w < f.x1 - f.x0 - 4 ? f.x1 : opt.width) - 2, xmin = (box_w < f.x1 - f.x0 - 4 ? f.x0 : 0) + 2;
  if (bx + box_w > xmax) bx = mx - off - box_w;
  if (bx < xmin) bx = std::clamp(mx - box_w / 2, xmin, std::max(xmin, xmax - box_w));
  if (by < f.y0 + 2) by = my + off;
  if (by + box_h > f.y1 - 2) by = std::max(f.y0 + 2, f.y1 - 2 - box_h);
  out.marker_radius = marker_r;
  if (out.max_in_view) out.label_box = {bx, by, bx + box_w, by + box_h};

  {
    Canvas c(res.gl, opt.width, opt.height);
    c.set_colormap(viridis_rgb8());
    c.clip(f.x0, f.y0, f.x1, f.y1);
    const double axis_x = f.x_of(0.0);
    for (int side = 0; side < (opt.mirror ? 2 : 1); ++side) {
      c.mirror(side == 1, axis_x);
      c.triangles(air_xy, kAir);
      c.triangles(other_xy, kNonIron);
      c.map_triangles(iron_xyt);
      c.triangles(above_xy, kSaturated);
      c.hatched_triangles(above_xy, kHatch, hatch_period, hatch_width);
      c.lines(flux_xy, {110, 110, 110, 255}, static_cast<float>(0.8 * L.line_w));
      c.lines(knee_xy, {0, 0, 0, 255}, static_cast<float>(1.5 * L.line_w));
      c.lines(outline_xy, {30, 30, 30, 255}, static_cast<float>(1.3 * L.line_w));
    }
    c.mirror(false);
    if (opt.mirror) draw_symmetry_axis(c, L);
    c.no_clip();
    if (out.max_in_view) {
      // Leader line, ring (white halo under black), cross, label box.
      std::vector<float> ring;
      constexpr int kSeg = 40;
      for (int k = 0; k < kSeg; ++k) {
        const double a0 = 2 * std::numbers::pi * k / kSeg, a1 = 2 * std::numbers::pi * (k + 1) / kSeg;
        ring.insert(ring.end(), {float(mx + marker_r * std::cos(a0)), float(my + marker_r * std::sin(a0)),
                                 float(mx + marker_r * std::cos(a1)), float(my + marker_r * std::sin(a1))});
      }
      const double cx = std::clamp(mx, bx, bx + box_w), cy = std::clamp(my, by, by + box_h);
      const double d = std::hypot(cx - mx, cy - my);
      std::vector<float> leader;
      if (d > marker_r) leader = {float(mx + (cx - mx) * marker_r / d), float(my + (cy - my) * marker_r / d), float(cx), float(cy)};
      const double arm = 1.6 * marker_r;
      const std::vector<float> cross = {float(mx - arm), float(my), float(mx + arm), float(my),
                                        float(mx), float(my - arm), float(mx), float(my + arm)};
      const auto lw = static_cast<float>(1.3 * L.line_w);
      c.lines(ring, {255, 255, 255, 255}, 3 * lw);
      c.lines(cross, {255, 255, 255, 255}, 3 * lw);
      c.lines(leader, {255, 255, 255, 255}, 3 * lw);
      c.lines(ring, {0, 0, 0, 255}, lw);
      c.lines(cross, {0, 0, 0, 255}, lw);
      c.lines(leader, {0, 0, 0, 255}, lw);
      c.rect(bx, by, bx + box_w, by + box_h, {255, 255, 255, 225});
      c.rect_outline(bx, by, bx + box_w, by + box_h, kFrame, std::max(1.0f, lw * 0.8f));
    }
    draw_axes_gl(c, L);
    draw_colorbar_gl(c, L, f.cbar_ticks);
    // Box above the colour bar: "above the knee".
    const std::vector<float> box = {float(f.cbar_x0), float(L.cbar_box_y0), float(f.cbar_x1), float(L.cbar_box_y0),
                                    float(f.cbar_x1), float(L.cbar_box_y1), float(f.cbar_x0), float(L.cbar_box_y0),
                                    float(f.cbar_x1), float(L.cbar_box_y1), float(f.cbar_x0), float(L.cbar_box_y1)};
    c.triangles(box, kSaturated);
    c.hatched_triangles(box, kHatch, hatch_period, hatch_width);
    c.rect_outline(f.cbar_x0, L.cbar_box_y0, f.cbar_x1, L.cbar_box_y1, kFrame, static_cast<float>(std::max(1.0, L.s / 16.0)));
    lap("gl submit");
    out.image = c.read();
    lap("gl finish+read");
  }
  draw_axes_text(out.image, L, res.regular);
  bool one_knee = true;
  double knee0 = -1;
  for (const auto& r : regions)
    if (r.is_iron) {
      if (knee0 < 0) knee0 = r.knee;
      one_knee = one_knee && std::abs(r.knee - knee0) <= 1e-12 * knee0;
    }
  std::string cbar_label = "|B| / B_knee";
  if (knee0 > 0 && one_knee) cbar_label += fmt::format("   (B_knee = {:g} T)", knee0);
  draw_colorbar_text(out.image, L, cticks, cbar_label, res.regular);
  if (L.text)
    res.regular.draw(out.image, f.cbar_x1 + L.tick_len + 0.3 * L.s,
                     0.5 * (L.cbar_box_y0 + L.cbar_box_y1) + 0.35 * res.regular.ascent(L.tick_px), "> 1", L.tick_px, kText);
  if (out.max_in_view && L.text) {
    const double x = bx + 0.4 * L.s;
    const double y = by + 0.25 * L.s + res.regular.ascent(lpx);
    for (std::size_t i = 0; i < label.size(); ++i)
      res.regular.draw(out.image, x, y + 1.25 * lpx * static_cast<double>(i), label[i], lpx, kText);
  }
  std::string sub;
  if (!out.any_iron) sub = "Iron saturation: no iron regions in this model";
  else if (out.saturated)
    sub = fmt::format("Iron saturation |B| / B_knee: ABOVE the knee where hatched red (max {:.2f} × B_knee)", out.max_ratio);
  else
    sub = fmt::format("Iron saturation |B| / B_knee: below the knee everywhere (max {:.2f} × B_knee)", out.max_ratio);
  if (out.any_iron && !out.max_in_view)
    sub += fmt::format("; max at r = {:.1f}, z = {:.1f} mm, outside the view", out.max_at.x() / common::units::mm,
                       out.max_at.y() / common::units::mm);
  draw_titles(out.image, L, opt.title, sub, res);
  lap("text");
  out.frame = f;
  return out;
}

}  // namespace vca::render::detail
