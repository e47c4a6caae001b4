#include "layout.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include <vca/common/error.hpp>
#include <vca/common/units.hpp>

namespace vca::render::detail {

std::string format_flux(double wb) {
  struct P {
    double f;
    const char* name;
  };
  for (const P& p : {P{1, "Wb"}, P{1e-3, "mWb"}, P{1e-6, "µWb"}, P{1e-9, "nWb"}})
    if (std::abs(wb) >= p.f * (1 - 1e-9)) return fmt::format("{:g} {}", wb / p.f, p.name);
  return fmt::format("{:.3g} Wb", wb);
}

namespace {

// The automatic window: the focus box plus 8 % of its larger side, inside the mesh, then widened
// towards the plot area's aspect ratio (more of the surrounding field instead of white space),
// but to at most 1.6 times its extent along that axis and never beyond the mesh: a tall
// actuator in a wide image keeps some white space rather than showing mostly empty air.
mesh::Box auto_window(const LayoutSpec& spec, double aspect) {
  const mesh::Box& m = spec.mesh_box;
  mesh::Box w = spec.focus;
  const double pad = 0.08 * std::max(w.r1 - w.r0, w.z1 - w.z0);
  w = {std::max(m.r0, w.r0 - pad), std::min(m.r1, w.r1 + pad), std::max(m.z0, w.z0 - pad),
       std::min(m.z1, w.z1 + pad)};
  const double r_max = m.r1;
  if (spec.mirror) w.r0 = -w.r1;
  constexpr double kMaxGrow = 1.6;
  const double ww = w.r1 - w.r0, wh = w.z1 - w.z0;
  if (ww < aspect * wh) {
    const double extra = std::min(aspect * wh, kMaxGrow * ww) - ww;
    if (spec.mirror) {
      w.r1 = std::min(r_max, w.r1 + extra / 2);
      w.r0 = -w.r1;
    } else {
      w.r1 = std::min(r_max, w.r1 + extra);
    }
  } else {
    const double extra = std::min(ww / aspect, kMaxGrow * wh) - wh;
    w.z0 -= extra / 2;
    w.z1 += extra / 2;
    if (w.z0 < m.z0) w.z1 = std::min(m.z1, w.z1 + (m.z0 - w.z0)), w.z0 = m.z0;
    if (w.z1 > m.z1) w.z0 = std::max(m.z0, w.z0 - (w.z1 - m.z1)), w.z1 = m.z1;
  }
  return w;
}

}  // namespace

namespace {
// A thumbnail: no text; a 1 px margin, the colour bar a strip of 6 % of the width at the right.
Layout thumbnail_layout(const LayoutSpec& spec) {
  const int W = spec.width, H = spec.height;
  Layout L;
  L.text = false;
  L.s = std::max(1.0, std::min(W, H) / 40.0);
  L.tick_len = 0;
  L.line_w = 1.0;
  const double m = 1, cbar_w = std::max(3.0, 0.06 * W), cbar_gap = std::max(2.0, 0.02 * W);
  const double aw = W - 2 * m - cbar_gap - cbar_w, ah = H - 2 * m;
  const mesh::Box window = spec.window ? *spec.window : auto_window(spec, aw / ah);
  const double ww = window.r1 - window.r0, wh = window.z1 - window.z0;
  const double scale = std::min(aw / ww, ah / wh);
  PlotFrame& f = L.frame;
  f.window = window;
  f.px_per_m = scale;
  f.x0 = std::round(m + (aw - ww * scale) / 2);
  f.y0 = std::round(m + (ah - wh * scale) / 2);
  f.x1 = f.x0 + ww * scale;
  f.y1 = f.y0 + wh * scale;
  f.cbar_x0 = std::round(W - m - cbar_w);
  f.cbar_x1 = W - m;
  f.cbar_y0 = m;
  f.cbar_y1 = H - m;
  if (spec.cbar_top_box) {
    L.cbar_box_y0 = f.cbar_y0;
    L.cbar_box_y1 = std::round(f.cbar_y0 + 0.1 * (f.cbar_y1 - f.cbar_y0));
    f.cbar_y0 = L.cbar_box_y1 + 1;
  }
  return L;
}
}  // namespace

Layout compute_layout(const LayoutSpec& spec, const Font& font) {
  const int W = spec.width, H = spec.height;
  if (W < 64 || H < 64 || W > 8192 || H > 8192)
    throw common::InputError("", "", 0, fmt::format("render: image size {}x{} outside 64..8192 px", W, H));
  if (spec.window && !(spec.window->r1 > spec.window->r0 && spec.window->z1 > spec.window->z0))
    throw common::InputError("", "", 0, "render: the view window is empty (need r1 > r0 and z1 > z0)");
  Layout L;
  // Base size: 1/45 of the height (24 px at 1080 rows), narrower images scale by width.
  L.s = std::clamp(std::min(H / 45.0, W / 60.0), 10.0, 48.0);
  const double s = L.s;
  L.title_px = 1.2 * s;
  L.subtitle_px = 0.9 * s;
  L.tick_px = 0.85 * s;
  L.label_px = 0.95 * s;
  L.tick_len = std::max(3.0, 0.35 * s);
  L.line_w = std::max(1.0, s / 18.0);
  const double m = 0.6 * s;  // outer margin
  const double top = m + 1.25 * L.title_px + 1.3 * L.subtitle_px + 0.6 * s;
  const double bottom = L.tick_len + 0.35 * s + 1.1 * L.tick_px + 0.5 * s + 1.1 * L.label_px + m;
  double cbar_label_w = 0;
  for (const auto& t : spec.cbar_labels) cbar_label_w = std::max(cbar_label_w, font.width(t, L.tick_px));
  const double cbar_w = 1.1 * s, cbar_gap = 1.4 * s;
  const double right = cbar_gap + cbar_w + L.tick_len + 0.3 * s + cbar_label_w + 0.5 * s + 1.2 * L.label_px + m;

  mesh::Box window{};
  double z_label_w = font.width("-000", L.tick_px);
  for (int pass = 0; pass < 2; ++pass) {
    const double left = m + 1.2 * L.label_px + 0.4 * s + z_label_w + 0.3 * s + L.tick_len;
    const double aw = W - left - right, ah = H - top - bottom;
    if (aw < 16 || ah < 16) return thumbnail_layout(spec);
    window = spec.window ? *spec.window : auto_window(spec, aw / ah);
    const double ww = window.r1 - window.r0, wh = window.z1 - window.z0;
    const double scale = std::min(aw / ww, ah / wh);
    const double pw = ww * scale, ph = wh * scale;
    // Centre the block [labels | plot | colour bar] horizontally, the plot vertically.
    const double x_start = (W - (left + pw + right)) / 2;
    PlotFrame& f = L.frame;
    f.window = window;
    f.px_per_m = scale;
    f.x0 = std::round(x_start + left);
    f.y0 = std::round(top + (ah - ph) / 2);
    f.x1 = f.x0 + pw;
    f.y1 = f.y0 + ph;
    L.r_ticks = nice_ticks(window.r0 / common::units::mm, window.r1 / common::units::mm, std::max(3, static_cast<int>(pw / (4.5 * s))));
    L.z_ticks = nice_ticks(window.z0 / common::units::mm, window.z1 / common::units::mm, std::max(2, static_cast<int>(ph / (3.5 * s))));
    z_label_w = 0;
    for (double v : L.z_ticks.values) z_label_w = std::max(z_label_w, font.width(tick_label(v, L.z_ticks), L.tick_px));
  }
  PlotFrame& f = L.frame;
  f.r_ticks.clear();
  f.z_ticks.clear();
  for (double v : L.r_ticks.values) f.r_ticks.push_back(v * common::units::mm);
  for (double v : L.z_ticks.values) f.z_ticks.push_back(v * common::units::mm);
  f.cbar_x0 = std::round(f.x1 + cbar_gap);
  f.cbar_x1 = f.cbar_x0 + std::round(cbar_w);
  f.cbar_y0 = f.y0;
  f.cbar_y1 = f.y1;
  if (spec.cbar_top_box) {
    const double box = std::max(1.6 * s, 0.1 * (f.y1 - f.y0));
    L.cbar_box_y0 = f.y0;
    L.cbar_box_y1 = std::round(f.y0 + box);
    f.cbar_y0 = std::round(L.cbar_box_y1 + 0.4 * s);
  }
  L.title_y = m + font.ascent(L.title_px);
  L.subtitle_y = L.title_y + font.descent(L.title_px) + 0.25 * s + font.ascent(L.subtitle_px);
  return L;
}

}  // namespace vca::render::detail
