#include <vca/plot/chart.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include <fmt/format.h>

#include <vca/common/error.hpp>
#include <vca/raster/draw.hpp>
#include <vca/raster/ticks.hpp>

namespace vca::plot {

using raster::Align;
using raster::Coverage;
using raster::Font;
using raster::Image;
using raster::TickSet;

int PlotFrame::to_px_x(double x) const { return static_cast<int>(std::floor(x_of(x))); }
int PlotFrame::to_px_y(double y) const { return static_cast<int>(std::floor(y_of(y))); }

namespace {

constexpr Color kBlack{0, 0, 0}, kGrid{225, 225, 225}, kLegendEdge{90, 90, 90}, kWhite{255, 255, 255};

// Text that is skipped when the figure has no font (Figure::require_font = false).
struct Text {
  const Font* font = nullptr;
  double width(const std::string& s, double px) const { return font ? font->width(s, px) : 0.0; }
  double ascent(double px) const { return font ? font->ascent(px) : 0.8 * px; }
  void draw(Image& img, double x, double y, const std::string& s, double px, Align al = Align::Left) const {
    if (font && !s.empty()) font->draw(img, x, y, s, px, kBlack, al);
  }
  void draw_up(Image& img, double x, double y, const std::string& s, double px) const {
    if (font && !s.empty()) font->draw_up(img, x, y, s, px, kBlack, Align::Center);
  }
};

bool finite_point(const Series& s, std::size_t i) { return std::isfinite(s.x[i]) && std::isfinite(s.y[i]); }
std::size_t points(const Series& s) { return std::min(s.x.size(), s.y.size()); }
bool is_line(Style st) { return st == Style::Line || st == Style::Dashed; }

// The axis range: the fixed one, or the data's (points with both coordinates finite) widened by
// the margin; a single value v gets v +- 5 % (+- 0.5 for v = 0), no data [0, 1].
Range axis_range(const Panel& p, bool x_axis) {
  if (const auto& fixed = x_axis ? p.x_range : p.y_range) {
    if (!(fixed->hi > fixed->lo) || !std::isfinite(fixed->hi - fixed->lo))
      throw common::InputError("", "", 0, fmt::format("plot '{}': fixed {} range needs finite lo < hi", p.title, x_axis ? "x" : "y"));
    return *fixed;
  }
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& s : p.series)
    for (std::size_t i = 0; i < points(s); ++i)
      if (finite_point(s, i)) {
        const double v = x_axis ? s.x[i] : s.y[i];
        lo = std::min(lo, v), hi = std::max(hi, v);
      }
  if (!(lo <= hi)) return {0, 1};
  if (hi - lo <= 1e-12 * std::max({1.0, std::abs(lo), std::abs(hi)})) {
    const double d = lo != 0 ? 0.05 * std::abs(lo) : 0.5;
    return {lo - d, hi + d};
  }
  const double m = (x_axis ? p.x_margin : p.y_margin) * (hi - lo);
  return {lo - m, hi + m};
}

// Reduce a long series to at most ~4 points per pixel column (first, min, max, last), which keeps
// the drawn envelope exact while bounding the drawing cost.
void decimate(const Series& s, const PlotFrame& f, std::vector<double>& xs, std::vector<double>& ys) {
  const std::size_t n = points(s);
  const int cols = f.right - f.left + 1;
  if (n <= static_cast<std::size_t>(8 * cols)) {
    xs.assign(s.x.begin(), s.x.begin() + static_cast<long>(n));
    ys.assign(s.y.begin(), s.y.begin() + static_cast<long>(n));
    return;
  }
  std::size_t i = 0;
  while (i < n) {
    const int col = f.to_px_x(s.x[i]);
    std::size_t j = i, imin = i, imax = i;
    while (j < n && f.to_px_x(s.x[j]) == col) {
      if (s.y[j] < s.y[imin]) imin = j;
      if (s.y[j] > s.y[imax]) imax = j;
      ++j;
    }
    const std::size_t idx[4] = {i, std::min(imin, imax), std::max(imin, imax), j - 1};
    for (std::size_t k = 0; k < 4; ++k)
      if (k == 0 || idx[k] != idx[k - 1]) {
        xs.push_back(s.x[idx[k]]);
        ys.push_back(s.y[idx[k]]);
      }
    i = j;
  }
}

// A polyline into the coverage mask; dashes run 10 px on, 6 px off along the whole path.
void add_polyline(Coverage& cov, const std::vector<double>& X, const std::vector<double>& Y, double width, bool dashed) {
  constexpr double kOn = 10, kPeriod = 16;
  double dash_pos = 0;
  for (std::size_t i = 1; i < X.size(); ++i) {
    if (!std::isfinite(X[i - 1]) || !std::isfinite(Y[i - 1]) || !std::isfinite(X[i]) || !std::isfinite(Y[i])) continue;
    const double xa = X[i - 1], ya = Y[i - 1], xb = X[i], yb = Y[i];
    if (!dashed) {
      cov.segment(xa, ya, xb, yb, width);
      continue;
    }
    const double len = std::hypot(xb - xa, yb - ya);
    double a = 0;
    while (a < len) {
      const double ph = std::fmod(dash_pos + a, kPeriod);
      const double run = std::min(ph < kOn ? kOn - ph : kPeriod - ph, len - a);
      if (ph < kOn) {
        const double s0 = a / len, s1 = (a + run) / len;
        cov.segment(xa + s0 * (xb - xa), ya + s0 * (yb - ya), xa + s1 * (xb - xa), ya + s1 * (yb - ya), width);
      }
      a += std::max(run, 1e-6);
    }
    dash_pos += len;
  }
}

// One marker at (X, Y) [px], blended on its own (overlapping dots of a cloud darken).
void draw_marker(Image& img, Coverage& cov, const Series& s, double X, double Y) {
  const double r = s.size;
  double alpha = 1.0;
  switch (s.style) {
    case Style::Dots: cov.disc(X, Y, r), alpha = 0.8; break;
    case Style::Disc: cov.disc(X, Y, r); break;
    case Style::Square: cov.box(X - r, Y - r, X + r, Y + r); break;
    case Style::Cross: {
      const double w = std::max(1.5, 0.35 * r);
      cov.segment(X - r, Y - r, X + r, Y + r, w);
      cov.segment(X - r, Y + r, X + r, Y - r, w);
      break;
    }
    case Style::Line:
    case Style::Dashed: return;
  }
  cov.composite(img, s.color, alpha);
}

void draw_series(Image& img, Coverage& cov, const Series& s, const PlotFrame& f) {
  if (is_line(s.style)) {
    std::vector<double> xs, ys;
    decimate(s, f, xs, ys);
    for (auto& v : xs) v = f.x_of(v);
    for (auto& v : ys) v = f.y_of(v);
    add_polyline(cov, xs, ys, s.size, s.style == Style::Dashed);
    cov.composite(img, s.color);
    return;
  }
  for (std::size_t i = 0; i < points(s); ++i)
    if (finite_point(s, i)) draw_marker(img, cov, s, f.x_of(s.x[i]), f.y_of(s.y[i]));
}

// Legend box inside the plot area: a sample of each named series and its name.
void draw_legend(Image& img, Coverage& cov, const Text& text, const Panel& p, PlotFrame& f, double fs) {
  double name_w = 0;
  int entries = 0;
  for (const auto& s : p.series)
    if (!s.name.empty()) name_w = std::max(name_w, text.width(s.name, fs)), ++entries;
  if (entries == 0 || !text.font) return;
  const double row = std::round(1.4 * fs);
  const int bw = static_cast<int>(std::ceil(name_w)) + 48, bh = static_cast<int>(entries * row) + 8;
  const bool right = p.legend == LegendPlace::TopRight || p.legend == LegendPlace::BottomRight;
  const bool top = p.legend == LegendPlace::TopRight || p.legend == LegendPlace::TopLeft;
  const int bx0 = right ? f.right - 8 - bw : f.left + 8, by0 = top ? f.top + 4 : f.bottom - 4 - bh;
  const int bx1 = bx0 + bw, by1 = by0 + bh;
  f.legend = {bx0, by0, bx1, by1};
  raster::fill_rect(img, bx0, by0, bx1, by1, kWhite, 0.9);
  raster::fill_rect(img, bx0, by0, bx1 + 1, by0 + 1, kLegendEdge);
  raster::fill_rect(img, bx0, by1, bx1 + 1, by1 + 1, kLegendEdge);
  raster::fill_rect(img, bx0, by0, bx0 + 1, by1, kLegendEdge);
  raster::fill_rect(img, bx1, by0, bx1 + 1, by1, kLegendEdge);
  cov.set_clip(raster::Clip::of(img));
  double ry = by0 + 4;
  for (const auto& s : p.series) {
    if (s.name.empty()) continue;
    const double cy = ry + 0.5 * row;
    if (is_line(s.style)) {
      add_polyline(cov, {bx0 + 6.0, bx0 + 36.0}, {cy, cy}, s.size, s.style == Style::Dashed);
      cov.composite(img, s.color);
    } else {
      draw_marker(img, cov, s, bx0 + 21.0, cy);
    }
    text.draw(img, bx0 + 42.0, cy + 0.35 * text.ascent(fs), s.name, fs);
    ry += row;
  }
}

PlotFrame draw_panel(Image& img, Coverage& cov, const Text& text, const Panel& p, int ox, int pw) {
  const int H = img.height;
  const double fs = std::max(11.0, H / 40.0);  // tick label size [px]
  const Range xr = axis_range(p, true), yr = axis_range(p, false);
  PlotFrame f;
  f.x0 = xr.lo, f.x1 = xr.hi, f.y0 = yr.lo, f.y1 = yr.hi;
  f.top = static_cast<int>(2.6 * fs);
  f.bottom = H - static_cast<int>(3.4 * fs);
  // Tick spacing at least 4 label heights in y and 5 in x (labels of up to ~7 digits fit).
  const TickSet yt = raster::nice_ticks(f.y0, f.y1, std::max(2, static_cast<int>((f.bottom - f.top) / (4 * fs))));
  double ylab_w = 0;
  for (double v : yt.values) ylab_w = std::max(ylab_w, text.width(raster::tick_label(v, yt), fs));
  f.left = ox + static_cast<int>(ylab_w + 2.6 * fs + 14);
  f.right = ox + pw - 1 - static_cast<int>(1.5 * fs);
  if (f.right - f.left < 16 || f.bottom - f.top < 16)
    throw common::InputError("", "", 0, fmt::format("plot '{}': {}x{} px is too small for the labels", p.title, pw, H));
  const TickSet xt = raster::nice_ticks(f.x0, f.x1, std::max(2, static_cast<int>((f.right - f.left) / (5 * fs))));

  // Grid, ticks and tick labels.
  const double mid = 0.35 * text.ascent(fs);  // baseline offset that centres digits on a row
  for (double v : yt.values) {
    const int py = f.to_px_y(v);
    raster::fill_rect(img, f.left, py, f.right + 1, py + 1, kGrid);
    raster::fill_rect(img, f.left - 5, py, f.left, py + 1, kBlack);
    text.draw(img, f.left - 8, py + 0.5 + mid, raster::tick_label(v, yt), fs, Align::Right);
  }
  for (double v : xt.values) {
    const int px = f.to_px_x(v);
    raster::fill_rect(img, px, f.top, px + 1, f.bottom + 1, kGrid);
    raster::fill_rect(img, px, f.bottom + 1, px + 1, f.bottom + 6, kBlack);
    text.draw(img, px + 0.5, f.bottom + 8 + text.ascent(fs), raster::tick_label(v, xt), fs, Align::Center);
  }
  // Data, clipped to the plot area.
  cov.set_clip({f.left, f.top, f.right + 1, f.bottom + 1});
  for (const auto& s : p.series) draw_series(img, cov, s, f);
  // Frame, labels, title, legend.
  raster::fill_rect(img, f.left, f.top, f.right + 1, f.top + 1, kBlack);
  raster::fill_rect(img, f.left, f.bottom, f.right + 1, f.bottom + 1, kBlack);
  raster::fill_rect(img, f.left, f.top, f.left + 1, f.bottom + 1, kBlack);
  raster::fill_rect(img, f.right, f.top, f.right + 1, f.bottom + 1, kBlack);
  const double cx = 0.5 * (f.left + f.right + 1);
  text.draw(img, cx, 0.6 * fs + text.ascent(1.25 * fs), p.title, 1.25 * fs, Align::Center);
  text.draw(img, cx, f.bottom + 1.9 * fs + text.ascent(1.1 * fs), p.xlabel, 1.1 * fs, Align::Center);
  text.draw_up(img, ox + 4 + text.ascent(1.1 * fs), 0.5 * (f.top + f.bottom + 1), p.ylabel, 1.1 * fs);
  draw_legend(img, cov, text, p, f, fs);
  return f;
}

}  // namespace

RenderedFigure render(const Figure& fig) {
  if (fig.width < 64 || fig.height < 64 || fig.width > 8192 || fig.height > 8192)
    throw common::InputError("", "", 0, fmt::format("plot: figure size {}x{} outside 64..8192 px", fig.width, fig.height));
  if (fig.panels.empty()) throw std::invalid_argument("plot: a figure needs at least one panel");
  std::unique_ptr<Font> font;
  try {
    font = std::make_unique<Font>(fig.font);
  } catch (const std::runtime_error&) {
    if (fig.require_font) throw;
  }
  RenderedFigure out;
  out.text = font != nullptr;
  out.image = Image(fig.width, fig.height);
  Coverage cov(fig.width, fig.height);
  const Text text{font.get()};
  const int n = static_cast<int>(fig.panels.size());
  for (int i = 0; i < n; ++i) {
    const int x0 = i * fig.width / n, x1 = (i + 1) * fig.width / n;
    out.frames.push_back(draw_panel(out.image, cov, text, fig.panels[static_cast<std::size_t>(i)], x0, x1 - x0));
  }
  return out;
}

}  // namespace vca::plot
