#include "plot_common.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include <vca/common/error.hpp>
#include <vca/common/log.hpp>
#include <vca/common/units.hpp>

namespace vca::render::detail {

PhaseTimer::PhaseTimer(const char* plot) : plot_(plot), t0_(std::chrono::steady_clock::now()) {}

void PhaseTimer::operator()(const char* phase) {
  const auto t = std::chrono::steady_clock::now();
  common::log::debug("render: {} {} {:.1f} ms", plot_, phase, std::chrono::duration<double, std::milli>(t - t0_).count());
  t0_ = t;
}

void check_field(const mesh::TriMesh& mesh, std::span<const double> f, const char* name) {
  if (f.size() != mesh.nodes.size())
    throw std::invalid_argument(fmt::format("render: {} has {} values for {} mesh nodes", name, f.size(), mesh.nodes.size()));
  for (std::size_t i = 0; i < f.size(); ++i)
    if (!std::isfinite(f[i])) throw std::invalid_argument(fmt::format("render: {} is not finite at node {}", name, i));
  if (mesh.tri_region.size() != mesh.num_triangles())
    throw std::invalid_argument("render: the mesh needs one region per triangle");
  for (int r : mesh.tri_region)
    if (r < 0 || static_cast<std::size_t>(r) >= mesh.regions.size())
      throw std::invalid_argument(fmt::format("render: region index {} out of range", r));
  if (mesh.num_triangles() == 0) throw std::invalid_argument("render: the mesh has no triangles");
}

BSource BSource::make(const mesh::TriMesh& mesh, std::span<const double> nodal, std::span<const double> element) {
  BSource b;
  b.npe = mesh.order == 2 ? 6 : 3;
  if (!element.empty()) {
    const std::size_t want = mesh.num_triangles() * static_cast<std::size_t>(b.npe);
    if (element.size() != want)
      throw std::invalid_argument(fmt::format("render: element-wise B_mag has {} values for {} triangles x {} nodes",
                                              element.size(), mesh.num_triangles(), b.npe));
    for (std::size_t i = 0; i < element.size(); ++i)
      if (!std::isfinite(element[i])) throw std::invalid_argument(fmt::format("render: B_mag is not finite at entry {}", i));
    b.element = element;
  } else {
    check_field(mesh, nodal, "B_mag");
    b.nodal = nodal;
  }
  return b;
}

namespace {
mesh::Box bbox_of(const mesh::TriMesh& mesh, const std::vector<char>* mask) {
  mesh::Box b{1e300, -1e300, 1e300, -1e300};
  for (std::size_t t = 0; t < mesh.num_triangles(); ++t) {
    if (mask && !(*mask)[t]) continue;
    const int n = mesh.order == 2 ? 6 : 3;
    for (int k = 0; k < n; ++k) {
      const int id = k < 3 ? mesh.tri[t][k] : mesh.tri_mid[t][k - 3];
      const auto& p = mesh.nodes[id];
      b.r0 = std::min(b.r0, p.x()), b.r1 = std::max(b.r1, p.x());
      b.z0 = std::min(b.z0, p.y()), b.z1 = std::max(b.z1, p.y());
    }
  }
  return b;
}
}  // namespace

mesh::Box mesh_box(const mesh::TriMesh& mesh) { return bbox_of(mesh, nullptr); }

mesh::Box focus_box(const mesh::TriMesh& mesh) {
  std::vector<char> normal(mesh.num_triangles(), 0);
  bool any = false;
  for (std::size_t t = 0; t < mesh.num_triangles(); ++t)
    if (mesh.regions[static_cast<std::size_t>(mesh.tri_region[t])].kind == mesh::RegionKind::Normal) normal[t] = 1, any = true;
  return any ? bbox_of(mesh, &normal) : mesh_box(mesh);
}

LayoutSpec layout_spec(const mesh::TriMesh& mesh, const PlotOptions& opt) {
  LayoutSpec spec;
  spec.width = opt.width;
  spec.height = opt.height;
  spec.mirror = opt.mirror;
  spec.mesh_box = mesh_box(mesh);
  spec.focus = focus_box(mesh);
  spec.window = opt.window;
  return spec;
}

std::vector<char> visible_triangles(const mesh::TriMesh& mesh, const mesh::Box& w, bool mirror) {
  std::vector<char> vis(mesh.num_triangles(), 0);
  for (std::size_t t = 0; t < mesh.num_triangles(); ++t) {
    // The open-boundary shell carries the mapped (computational) field, not the physical one.
    if (mesh.regions[static_cast<std::size_t>(mesh.tri_region[t])].kind == mesh::RegionKind::Shell) continue;
    double r0 = 1e300, r1 = -1e300, z0 = 1e300, z1 = -1e300;
    const int n = mesh.order == 2 ? 6 : 3;
    for (int k = 0; k < n; ++k) {
      const auto& p = mesh.nodes[k < 3 ? mesh.tri[t][k] : mesh.tri_mid[t][k - 3]];
      r0 = std::min(r0, p.x()), r1 = std::max(r1, p.x()), z0 = std::min(z0, p.y()), z1 = std::max(z1, p.y());
    }
    if (z1 < w.z0 || z0 > w.z1) continue;
    const bool right = !(r1 < w.r0 || r0 > w.r1);
    const bool left = mirror && !(-r0 < w.r0 || -r1 > w.r1);
    vis[t] = right || left;
  }
  return vis;
}

std::vector<int> subdivision_levels(const mesh::TriMesh& mesh, const std::vector<char>& visible,
                                    double px_per_m, int fixed) {
  if (fixed != 0 && (fixed < 1 || fixed > 16 || (fixed & (fixed - 1)) != 0))
    throw common::InputError("", "", 0, fmt::format("render: subdivision {} is not 0 (automatic) or a power of two 1..16", fixed));
  std::vector<int> level(mesh.num_triangles(), 0);
  for (std::size_t t = 0; t < mesh.num_triangles(); ++t) {
    if (!visible[t]) continue;
    if (mesh.order != 2) {
      level[t] = 1;
      continue;
    }
    if (fixed > 0) {
      level[t] = fixed;
      continue;
    }
    // Longest edge in pixels; sub-triangle edges of <= 6 px keep the piecewise-linear colour
    // and contour error of a quadratic field below ~1/50 of its variation over the element.
    double len = 0;
    for (int k = 0; k < 3; ++k)
      len = std::max(len, (mesh.nodes[mesh.tri[t][k]] - mesh.nodes[mesh.tri[t][(k + 1) % 3]]).norm() * px_per_m);
    int n = 2;
    while (n < 16 && len / n > 6.0) n *= 2;
    level[t] = n;
  }
  return level;
}

double flux_spacing(double psi_min, double psi_max, const PlotOptions& opt) {
  constexpr double two_pi = 2 * std::numbers::pi;
  if (opt.flux_per_line) {
    if (!(*opt.flux_per_line > 0)) throw common::InputError("", "", 0, "render: flux_per_line must be positive");
    return *opt.flux_per_line / two_pi;
  }
  if (opt.flux_lines < 1) throw common::InputError("", "", 0, "render: flux_lines must be at least 1");
  return psi_max > psi_min ? nearest_125(two_pi * (psi_max - psi_min) / opt.flux_lines) / two_pi : 0.0;
}

std::vector<double> flux_levels(double psi_min, double psi_max, const PlotOptions& opt, double& dpsi) {
  dpsi = flux_spacing(psi_min, psi_max, opt);
  std::vector<double> levels;
  if (!(dpsi > 0) || !(psi_max > psi_min)) return levels;
  const double k0 = std::ceil(psi_min / dpsi), k1 = std::floor(psi_max / dpsi);
  // Negated so that a non-finite count (flux_per_line = 1e-300 makes psi / dpsi overflow) fails too.
  if (!(k1 - k0 <= 2000)) throw common::InputError("", "", 0, "render: more than 2000 flux lines in view; raise flux_per_line");
  const double eps = 1e-9 * (psi_max - psi_min);
  for (double k = k0; k <= k1; k += 1)
    if (k * dpsi > psi_min + eps && k * dpsi < psi_max - eps) levels.push_back(k * dpsi);
  return levels;
}

std::vector<Segment> outline_segments(const mesh::TriMesh& mesh, const EdgeTable& edges, const std::vector<char>& vis,
                                      const PlotOptions& opt) {
  std::vector<char> hidden;
  if (!opt.hidden_outlines.empty()) {
    hidden.assign(mesh.regions.size(), 0);
    for (const auto& name : opt.hidden_outlines) {
      const auto it = std::find_if(mesh.regions.begin(), mesh.regions.end(), [&](const auto& r) { return r.name == name; });
      if (it == mesh.regions.end())
        throw std::invalid_argument(fmt::format("render: hidden_outlines names '{}', which is no region of the mesh", name));
      hidden[static_cast<std::size_t>(it - mesh.regions.begin())] = 1;
    }
  }
  std::vector<Segment> segs = region_outlines(mesh, edges, vis, hidden);
  for (const auto& poly : opt.outlines) {
    const auto& v = poly.vertices;
    if (v.size() < 2) throw std::invalid_argument("render: an extra outline needs at least two vertices");
    for (std::size_t k = 0; k < v.size(); ++k) {
      if (!v[k].allFinite()) throw std::invalid_argument("render: an extra outline has a non-finite vertex");
      if (v.size() > 2 || k == 0) segs.push_back({v[k], v[(k + 1) % v.size()]});
    }
  }
  return segs;
}

std::vector<float> pixel_segments(const std::vector<Segment>& segs, const PlotFrame& f) {
  std::vector<float> xy;
  xy.reserve(segs.size() * 4);
  for (const auto& s : segs) {
    xy.push_back(static_cast<float>(f.x_of(s.a.x())));
    xy.push_back(static_cast<float>(f.y_of(s.a.y())));
    xy.push_back(static_cast<float>(f.x_of(s.b.x())));
    xy.push_back(static_cast<float>(f.y_of(s.b.y())));
  }
  return xy;
}

void draw_symmetry_axis(Canvas& c, const Layout& L) {
  const PlotFrame& f = L.frame;
  const double x = f.x_of(0.0), dash = 1.2 * L.s, dot = 0.2 * L.s, gap = 0.3 * L.s;
  std::vector<float> xy;
  for (double y = f.y0; y < f.y1; y += dash + dot + 2 * gap) {
    xy.insert(xy.end(), {float(x), float(y), float(x), float(std::min(f.y1, y + dash))});
    const double yd = y + dash + gap;
    if (yd < f.y1) xy.insert(xy.end(), {float(x), float(yd), float(x), float(std::min(f.y1, yd + dot))});
  }
  c.lines(xy, {40, 40, 40, 255}, static_cast<float>(L.line_w));
}

void draw_axes_gl(Canvas& c, const Layout& L) {
  const PlotFrame& f = L.frame;
  const float w = static_cast<float>(std::max(1.0, L.s / 16.0));
  c.rect_outline(f.x0, f.y0, f.x1, f.y1, kFrame, w);
  const double hw = w / 2;
  for (double r : f.r_ticks) {
    const double x = f.x_of(r);
    c.rect(x - hw, f.y1, x + hw, f.y1 + L.tick_len, kFrame);
  }
  for (double z : f.z_ticks) {
    const double y = f.y_of(z);
    c.rect(f.x0 - L.tick_len, y - hw, f.x0, y + hw, kFrame);
  }
}

void draw_colorbar_gl(Canvas& c, const Layout& L, const std::vector<double>& ticks) {
  const PlotFrame& f = L.frame;
  c.map_ramp(f.cbar_x0, f.cbar_y0, f.cbar_x1, f.cbar_y1, 0.0f, 1.0f);
  const float w = static_cast<float>(std::max(1.0, L.s / 16.0));
  c.rect_outline(f.cbar_x0, f.cbar_y0, f.cbar_x1, f.cbar_y1, kFrame, w);
  const double hw = w / 2;
  for (double v : ticks) {
    const double y = f.cbar_y_of(v);
    c.rect(f.cbar_x1, y - hw, f.cbar_x1 + L.tick_len, y + hw, kFrame);
  }
}

void draw_axes_text(Image& img, const Layout& L, const Font& font) {
  if (!L.text) return;
  const PlotFrame& f = L.frame;
  const double y_lab = f.y1 + L.tick_len + 0.3 * L.s + font.ascent(L.tick_px);
  for (std::size_t i = 0; i < L.r_ticks.values.size(); ++i)
    font.draw(img, f.x_of(f.r_ticks[i]), y_lab, tick_label(L.r_ticks.values[i], L.r_ticks), L.tick_px, kText, Align::Center);
  const double mid_y = 0.35 * font.ascent(L.tick_px);
  double widest = 0;
  for (std::size_t i = 0; i < L.z_ticks.values.size(); ++i) {
    const std::string s = tick_label(L.z_ticks.values[i], L.z_ticks);
    widest = std::max(widest, font.width(s, L.tick_px));
    font.draw(img, f.x0 - L.tick_len - 0.3 * L.s, f.y_of(f.z_ticks[i]) + mid_y, s, L.tick_px, kText, Align::Right);
  }
  font.draw(img, 0.5 * (f.x0 + f.x1), y_lab + font.descent(L.tick_px) + 0.45 * L.s + font.ascent(L.label_px), "r [mm]",
            L.label_px, kText, Align::Center);
  font.draw_up(img, f.x0 - L.tick_len - 0.3 * L.s - widest - 0.45 * L.s - font.descent(L.label_px), 0.5 * (f.y0 + f.y1),
               "z [mm]", L.label_px, kText, Align::Center);
}

void draw_colorbar_text(Image& img, const Layout& L, const TickSet& ticks, const std::string& label,
                        const Font& font) {
  if (!L.text) return;
  const PlotFrame& f = L.frame;
  const double x = f.cbar_x1 + L.tick_len + 0.3 * L.s;
  const double mid_y = 0.35 * font.ascent(L.tick_px);
  double widest = 0;
  for (double v : ticks.values) {
    const std::string s = tick_label(v, ticks);
    widest = std::max(widest, font.width(s, L.tick_px));
    font.draw(img, x, f.cbar_y_of(v) + mid_y, s, L.tick_px, kText);
  }
  font.draw_up(img, x + widest + 0.5 * L.s + font.ascent(L.label_px), 0.5 * (f.cbar_y0 + f.cbar_y1), label, L.label_px,
               kText, Align::Center);
}

void draw_titles(Image& img, const Layout& L, const std::string& title, const std::string& subtitle,
                 const Resources& res) {
  if (!L.text) return;
  const double cx = 0.5 * (L.frame.x0 + L.frame.cbar_x1);
  if (!title.empty()) res.bold.draw(img, cx, L.title_y, title, L.title_px, kText, Align::Center);
  res.regular.draw(img, cx, title.empty() ? L.title_y : L.subtitle_y, subtitle, L.subtitle_px, kText, Align::Center);
}

}  // namespace vca::render::detail
