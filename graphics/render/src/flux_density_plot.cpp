// The flux-density map: |B| through viridis, flux lines psi = k dpsi, region outlines, axes,
// colour bar, title (docs/theory.md section 4).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include <vca/common/error.hpp>
#include <vca/render/colormap.hpp>

#include "plot_common.hpp"
#include "plots.hpp"

namespace vca::render::detail {

namespace {
constexpr double kTwoPi = 2 * std::numbers::pi;
}  // namespace

Layout flux_density_layout(const Resources& res, const mesh::TriMesh& mesh, const PlotOptions& opt, double est_hi) {
  LayoutSpec spec = layout_spec(mesh, opt);
  const TickSet t = nice_ticks(0, est_hi, 6);
  for (double v : t.values) spec.cbar_labels.push_back(tick_label(v, t));
  return compute_layout(spec, res.regular);
}

FluxDensityImage draw_flux_density(Resources& res, const mesh::TriMesh& mesh, std::span<const double> psi,
                                   const BSource& B, const PlotOptions& opt) {
  PhaseTimer lap("flux_density");
  check_field(mesh, psi, "psi");
  const EdgeTable edges = build_edges(mesh);
  lap("check+edges");

  // Colour-bar labels for the layout's width estimate: the range over the whole mesh.
  const auto all = B.is_element() ? B.element : B.nodal;
  const double B_all = *std::max_element(all.begin(), all.end());
  const double est_hi = opt.B_max.value_or(B_all > 0 ? B_all : 1.0);
  Layout L = flux_density_layout(res, mesh, opt, est_hi);
  PlotFrame& f = L.frame;

  const std::vector<char> vis = visible_triangles(mesh, f.window, opt.mirror);
  FluxDensityImage out;
  double psi_min = 1e300, psi_max = -1e300;
  for (std::size_t t = 0; t < mesh.num_triangles(); ++t) {
    if (!vis[t]) continue;
    const int n = mesh.order == 2 ? 6 : 3;
    for (int k = 0; k < n; ++k) {
      const int id = k < 3 ? mesh.tri[t][k] : mesh.tri_mid[t][k - 3];
      out.B_max_in_view = std::max(out.B_max_in_view, B.node_value(mesh, t, k));
      psi_min = std::min(psi_min, psi[id]);
      psi_max = std::max(psi_max, psi[id]);
    }
  }
  // Colour bar [0, B_max]: |B| >= 0, so zero is the natural bottom (one scale for all frames).
  if (opt.B_max && !(*opt.B_max > 0)) throw common::InputError("", "", 0, "render: B_max must be positive");
  f.cbar_lo = 0;
  f.cbar_hi = opt.B_max.value_or(out.B_max_in_view > 0 ? out.B_max_in_view : 1.0);
  const TickSet cticks = nice_ticks(f.cbar_lo, f.cbar_hi, std::max(3, static_cast<int>((f.cbar_y1 - f.cbar_y0) / (3 * L.s))));
  f.cbar_ticks = cticks.values;

  // Flux lines (T4.2).
  if (psi_min <= psi_max) out.psi_levels = flux_levels(psi_min, psi_max, opt, out.dpsi);

  lap("layout+ranges");
  const std::vector<int> level = subdivision_levels(mesh, vis, f.px_per_m, opt.subdivision);
  for (int n : level) out.subdivision = std::max(out.subdivision, n);
  const Tessellation tess = tessellate(mesh, edges, B.tess_fields(psi), level, B.is_element());
  out.sub_triangles = tess.tri.size();
  lap("tessellate");

  // Per sub-triangle vertex: pixel position and colour-map coordinate t = |B| / B_max.
  const double t_scale = 1.0 / (f.cbar_hi - f.cbar_lo);
  auto fill = [&](std::size_t first, std::size_t n, float* p) {
    for (std::size_t s = first; s < first + n; ++s)
      for (int k = 0; k < 3; ++k) {
        const auto i = static_cast<std::size_t>(tess.tri[s][k]);
        *p++ = static_cast<float>(f.x_of(tess.points[i].x()));
        *p++ = static_cast<float>(f.y_of(tess.points[i].y()));
        *p++ = static_cast<float>(std::clamp((B.at(mesh, tess, s, k) - f.cbar_lo) * t_scale, 0.0, 1.0));
      }
  };

  std::vector<Segment> flux;
  for (auto& segs : contour_segments(tess, 0, out.psi_levels)) flux.insert(flux.end(), segs.begin(), segs.end());
  const std::vector<float> flux_xy = pixel_segments(flux, f);
  const std::vector<float> outline_xy = pixel_segments(outline_segments(mesh, edges, vis, opt), f);

  lap("arrays+contours+outlines");
  {
    Canvas c(res.gl, opt.width, opt.height);
    lap("canvas");
    c.set_colormap(viridis_rgb8());
    c.clip(f.x0, f.y0, f.x1, f.y1);
    const double axis_x = f.x_of(0.0);
    for (int side = 0; side < (opt.mirror ? 2 : 1); ++side) {
      c.mirror(side == 1, axis_x);
      c.map_triangles(tess.tri.size(), fill);
      c.lines(outline_xy, {235, 235, 235, 255}, static_cast<float>(1.4 * L.line_w));
      c.lines(flux_xy, {10, 10, 10, 255}, static_cast<float>(L.line_w));
    }
    c.mirror(false);
    if (opt.mirror) draw_symmetry_axis(c, L);
    c.no_clip();
    draw_axes_gl(c, L);
    draw_colorbar_gl(c, L, f.cbar_ticks);
    lap("gl submit");
    out.image = c.read();
    lap("gl finish+read");
  }
  draw_axes_text(out.image, L, res.regular);
  draw_colorbar_text(out.image, L, cticks, "|B| [T]", res.regular);
  std::string sub = "Flux density |B| [T]";
  if (out.dpsi > 0) sub += fmt::format(" and flux lines, {} between neighbouring lines", format_flux(kTwoPi * out.dpsi));
  draw_titles(out.image, L, opt.title, sub, res);
  lap("text");
  out.frame = f;
  return out;
}

}  // namespace vca::render::detail
