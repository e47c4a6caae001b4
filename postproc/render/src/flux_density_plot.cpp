// The flux-density map: |B| through viridis, flux lines psi = k dpsi, region outlines, axes,
// colour bar, title (docs/theory.md section 4).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include <vca/render/colormap.hpp>

#include "plot_common.hpp"
#include "plots.hpp"

namespace vca::render::detail {

namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

// Flux-line spacing (T4.2): the flux through the disc of radius r at height z is
// Phi(r, z) = 2 pi psi(r, z), so lines at psi_k = k dpsi carry 2 pi dpsi [Wb] between neighbours.
// Automatic spacing: the 1-2-5 value of 2 pi dpsi nearest to 2 pi (psi_max - psi_min) / N.
double choose_dpsi(double psi_min, double psi_max, const PlotOptions& opt) {
  if (opt.flux_per_line) {
    if (!(*opt.flux_per_line > 0)) throw std::invalid_argument("render: flux_per_line must be positive");
    return *opt.flux_per_line / kTwoPi;
  }
  if (opt.flux_lines < 1) throw std::invalid_argument("render: flux_lines must be at least 1");
  const double range = psi_max - psi_min;
  if (!(range > 0)) return 0;
  return nearest_125(kTwoPi * range / opt.flux_lines) / kTwoPi;
}

}  // namespace

FluxDensityImage draw_flux_density(Resources& res, const mesh::TriMesh& mesh, std::span<const double> psi,
                                   std::span<const double> B, const PlotOptions& opt) {
  PhaseTimer lap("flux_density");
  check_field(mesh, psi, "psi");
  check_field(mesh, B, "B_mag");
  const EdgeTable edges = build_edges(mesh);
  lap("check+edges");

  // Colour-bar labels for the layout's width estimate: the range over the whole mesh.
  const double B_all = *std::max_element(B.begin(), B.end());
  const double est_hi = opt.B_max.value_or(B_all > 0 ? B_all : 1.0);
  LayoutSpec spec;
  spec.width = opt.width;
  spec.height = opt.height;
  spec.mirror = opt.mirror;
  spec.mesh_box = mesh_box(mesh);
  spec.focus = focus_box(mesh);
  spec.window = opt.window;
  {
    const TickSet t = nice_ticks(0, est_hi, 6);
    for (double v : t.values) spec.cbar_labels.push_back(format_fixed(v, t.decimals));
  }
  Layout L = compute_layout(spec, res.regular);
  PlotFrame& f = L.frame;

  const std::vector<char> vis = visible_triangles(mesh, f.window, opt.mirror);
  FluxDensityImage out;
  double psi_min = 1e300, psi_max = -1e300;
  for (std::size_t t = 0; t < mesh.num_triangles(); ++t) {
    if (!vis[t]) continue;
    const int n = mesh.order == 2 ? 6 : 3;
    for (int k = 0; k < n; ++k) {
      const int id = k < 3 ? mesh.tri[t][k] : mesh.tri_mid[t][k - 3];
      out.B_max_in_view = std::max(out.B_max_in_view, B[id]);
      psi_min = std::min(psi_min, psi[id]);
      psi_max = std::max(psi_max, psi[id]);
    }
  }
  // Colour bar [0, B_max]: |B| >= 0, so zero is the natural bottom (one scale for all frames).
  if (opt.B_max && !(*opt.B_max > 0)) throw std::invalid_argument("render: B_max must be positive");
  f.cbar_lo = 0;
  f.cbar_hi = opt.B_max.value_or(out.B_max_in_view > 0 ? out.B_max_in_view : 1.0);
  const TickSet cticks = nice_ticks(f.cbar_lo, f.cbar_hi, std::max(3, static_cast<int>((f.cbar_y1 - f.cbar_y0) / (3 * L.s))));
  f.cbar_ticks = cticks.values;

  // Flux lines.
  if (psi_min <= psi_max) out.dpsi = choose_dpsi(psi_min, psi_max, opt);
  if (out.dpsi > 0) {
    const double k0 = std::ceil(psi_min / out.dpsi), k1 = std::floor(psi_max / out.dpsi);
    if (k1 - k0 > 2000) throw std::invalid_argument("render: more than 2000 flux lines in view; raise flux_per_line");
    // A level at the extreme psi in view touches the field only where it is extreme (psi = 0
    // on the axis r = 0): a degenerate contour, not a flux line.
    const double eps = 1e-9 * (psi_max - psi_min);
    for (double k = k0; k <= k1; k += 1)
      if (k * out.dpsi > psi_min + eps && k * out.dpsi < psi_max - eps) out.psi_levels.push_back(k * out.dpsi);
  }

  lap("layout+ranges");
  const std::vector<int> level = subdivision_levels(mesh, vis, f.px_per_m, opt.subdivision);
  for (int n : level) out.subdivision = std::max(out.subdivision, n);
  const Tessellation tess = tessellate(mesh, edges, {psi, B}, level);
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
        *p++ = static_cast<float>(std::clamp((tess.values[1][i] - f.cbar_lo) * t_scale, 0.0, 1.0));
      }
  };

  std::vector<Segment> flux;
  for (auto& segs : contour_segments(tess, 0, out.psi_levels)) flux.insert(flux.end(), segs.begin(), segs.end());
  const std::vector<float> flux_xy = pixel_segments(flux, f);
  const std::vector<float> outline_xy = pixel_segments(region_outlines(mesh, edges, vis), f);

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
  draw_colorbar_text(out.image, L, f.cbar_ticks, cticks.decimals, "|B| [T]", res.regular);
  std::string sub = "Flux density |B| [T]";
  if (out.dpsi > 0) sub += fmt::format(" and flux lines, {} between neighbouring lines", format_flux(kTwoPi * out.dpsi));
  draw_titles(out.image, L, opt.title, sub, res);
  lap("text");
  out.frame = f;
  return out;
}

}  // namespace vca::render::detail
