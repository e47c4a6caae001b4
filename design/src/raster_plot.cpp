#include "raster_plot.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>

#include <fmt/format.h>
#include <stb_image_write.h>
#include <stb_truetype.h>

namespace vca::design::plot {

namespace {

class Canvas {
 public:
  Canvas(int w, int h) : w_(w), h_(h), px_(static_cast<std::size_t>(w) * h * 3, 255) { reset_clip(); }
  int width() const { return w_; }
  int height() const { return h_; }
  const std::vector<unsigned char>& pixels() const { return px_; }

  // Blend colour c with coverage a in [0, 1] at (x, y).
  void blend(int x, int y, Color c, double a) {
    if (x < clip_x0_ || y < clip_y0_ || x >= clip_x1_ || y >= clip_y1_ || a <= 0) return;
    a = std::min(a, 1.0);
    unsigned char* p = &px_[(static_cast<std::size_t>(y) * w_ + x) * 3];
    p[0] = static_cast<unsigned char>(std::lround(p[0] * (1 - a) + c.r * a));
    p[1] = static_cast<unsigned char>(std::lround(p[1] * (1 - a) + c.g * a));
    p[2] = static_cast<unsigned char>(std::lround(p[2] * (1 - a) + c.b * a));
  }
  void set_clip(int x0, int y0, int x1, int y1) {
    clip_x0_ = std::max(0, x0);
    clip_y0_ = std::max(0, y0);
    clip_x1_ = std::min(w_, x1);
    clip_y1_ = std::min(h_, y1);
  }
  void reset_clip() { set_clip(0, 0, w_, h_); }

  void rect(int x0, int y0, int x1, int y1, Color c) {
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) blend(x, y, c, 1.0);
  }
  // Anti-aliased disc of radius rad centred at (cx, cy) (coverage by distance to the edge).
  void disc(double cx, double cy, double rad, Color c, double alpha = 1.0) {
    const int x0 = static_cast<int>(std::floor(cx - rad - 1)), x1 = static_cast<int>(std::ceil(cx + rad + 1));
    const int y0 = static_cast<int>(std::floor(cy - rad - 1)), y1 = static_cast<int>(std::ceil(cy + rad + 1));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const double d = std::hypot(x + 0.5 - cx, y + 0.5 - cy);
        blend(x, y, c, alpha * std::clamp(rad + 0.5 - d, 0.0, 1.0));
      }
  }
  // Anti-aliased segment of width wdt: coverage from the distance to the segment.
  void segment(double xa, double ya, double xb, double yb, double wdt, Color c) {
    const double hw = 0.5 * wdt;
    const int x0 = static_cast<int>(std::floor(std::min(xa, xb) - hw - 1));
    const int x1 = static_cast<int>(std::ceil(std::max(xa, xb) + hw + 1));
    const int y0 = static_cast<int>(std::floor(std::min(ya, yb) - hw - 1));
    const int y1 = static_cast<int>(std::ceil(std::max(ya, yb) + hw + 1));
    const double dx = xb - xa, dy = yb - ya, L2 = dx * dx + dy * dy;
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const double px = x + 0.5, py = y + 0.5;
        const double t = L2 > 0 ? std::clamp(((px - xa) * dx + (py - ya) * dy) / L2, 0.0, 1.0) : 0.0;
        const double d = std::hypot(px - (xa + t * dx), py - (ya + t * dy));
        // max-blend along a polyline would be better; a single pass per segment is enough here
        blend(x, y, c, std::clamp(hw + 0.5 - d, 0.0, 1.0));
      }
  }

 private:
  int w_, h_;
  std::vector<unsigned char> px_;
  int clip_x0_ = 0, clip_y0_ = 0, clip_x1_ = 0, clip_y1_ = 0;
};

class Font {
 public:
  explicit Font(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return;
    data_.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    if (data_.empty()) return;
    ok_ = stbtt_InitFont(&info_, data_.data(), stbtt_GetFontOffsetForIndex(data_.data(), 0)) != 0;
  }
  bool ok() const { return ok_; }

  double width(const std::string& s, double px) const {
    if (!ok_) return 0;
    const float sc = stbtt_ScaleForPixelHeight(&info_, static_cast<float>(px));
    double w = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      int adv, lsb;
      stbtt_GetCodepointHMetrics(&info_, static_cast<unsigned char>(s[i]), &adv, &lsb);
      w += adv * sc;
      if (i + 1 < s.size())
        w += sc * stbtt_GetCodepointKernAdvance(&info_, static_cast<unsigned char>(s[i]),
                                                static_cast<unsigned char>(s[i + 1]));
    }
    return w;
  }

  // Draw s with its baseline starting at (x, y). ax in {0, 0.5, 1}: left/centre/right aligned.
  // rotate: text runs upwards (for y-axis labels); (x, y) is then the baseline's centre.
  void draw(Canvas& cv, const std::string& s, double x, double y, double px, Color c, double ax = 0,
            bool rotate = false) const {
    if (!ok_) return;
    const float sc = stbtt_ScaleForPixelHeight(&info_, static_cast<float>(px));
    double pen = -ax * width(s, px);
    for (std::size_t i = 0; i < s.size(); ++i) {
      const int cp = static_cast<unsigned char>(s[i]);
      int w, h, xo, yo;
      unsigned char* bmp = stbtt_GetCodepointBitmap(&info_, 0, sc, cp, &w, &h, &xo, &yo);
      for (int j = 0; j < h; ++j)
        for (int k = 0; k < w; ++k) {
          const double a = bmp[j * w + k] / 255.0;
          const double u = pen + xo + k, v = yo + j;  // text frame: u along the baseline, v down
          if (!rotate)
            cv.blend(static_cast<int>(std::lround(x + u)), static_cast<int>(std::lround(y + v)), c, a);
          else
            cv.blend(static_cast<int>(std::lround(x + v)), static_cast<int>(std::lround(y - u)), c, a);
        }
      stbtt_FreeBitmap(bmp, nullptr);
      int adv, lsb;
      stbtt_GetCodepointHMetrics(&info_, cp, &adv, &lsb);
      pen += adv * sc;
      if (i + 1 < s.size()) pen += sc * stbtt_GetCodepointKernAdvance(&info_, cp, static_cast<unsigned char>(s[i + 1]));
    }
  }

 private:
  std::vector<unsigned char> data_;
  stbtt_fontinfo info_{};
  bool ok_ = false;
};

std::string tick_label(double v, double step) {
  const int decimals = std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
  if (std::abs(v) < 1e-12 * step) v = 0;
  return fmt::format("{:.{}f}", v, decimals);
}

void data_range(const Panel& p, bool xaxis, double& lo, double& hi) {
  lo = xaxis ? p.xlo : p.ylo;
  hi = xaxis ? p.xhi : p.yhi;
  if (lo < hi) return;
  lo = std::numeric_limits<double>::infinity();
  hi = -lo;
  for (const auto& s : p.series)
    for (double v : xaxis ? s.x : s.y)
      if (std::isfinite(v)) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
  if (!(lo <= hi)) lo = 0, hi = 1;
  if (hi - lo < 1e-12 * std::max(1.0, std::abs(hi))) lo -= 0.5, hi += 0.5;
  const double m = 0.05 * (hi - lo);
  lo -= m;
  hi += m;
}

const Color black{0, 0, 0}, grid{225, 225, 225}, axis_grey{90, 90, 90};

void draw_marker(Canvas& cv, const Series& s, double X, double Y) {
  switch (s.style) {
    case Style::Disc: cv.disc(X, Y, s.size, s.color); break;
    case Style::Square: {
      const int h = static_cast<int>(std::lround(s.size));
      cv.rect(static_cast<int>(X) - h, static_cast<int>(Y) - h, static_cast<int>(X) + h + 1, static_cast<int>(Y) + h + 1, s.color);
      break;
    }
    case Style::Cross:
      cv.segment(X - s.size, Y - s.size, X + s.size, Y + s.size, 2.5, s.color);
      cv.segment(X - s.size, Y + s.size, X + s.size, Y - s.size, 2.5, s.color);
      break;
    default: cv.disc(X, Y, s.size, s.color, 0.8); break;
  }
}

void draw_panel(Canvas& cv, const Font& font, const Panel& p, int x0, int y0, int w, int h) {
  const double fs = 15;                       // label font size [px]
  const int left = 70, right = 20, top = 40, bottom = 58;
  const int ax0 = x0 + left, ax1 = x0 + w - right, ay0 = y0 + top, ay1 = y0 + h - bottom;
  double xlo, xhi, ylo, yhi;
  data_range(p, true, xlo, xhi);
  data_range(p, false, ylo, yhi);
  auto X = [&](double v) { return ax0 + (v - xlo) / (xhi - xlo) * (ax1 - ax0); };
  auto Y = [&](double v) { return ay1 - (v - ylo) / (yhi - ylo) * (ay1 - ay0); };

  const auto xt = nice_ticks(xlo, xhi), yt = nice_ticks(ylo, yhi);
  const double xstep = xt.size() > 1 ? xt[1] - xt[0] : 1, ystep = yt.size() > 1 ? yt[1] - yt[0] : 1;
  for (double v : xt) cv.rect(static_cast<int>(std::lround(X(v))), ay0, static_cast<int>(std::lround(X(v))) + 1, ay1, grid);
  for (double v : yt) cv.rect(ax0, static_cast<int>(std::lround(Y(v))), ax1, static_cast<int>(std::lround(Y(v))) + 1, grid);

  cv.set_clip(ax0, ay0, ax1, ay1);
  for (const auto& s : p.series) {
    if (s.style == Style::Line || s.style == Style::DashedLine) {
      double run = 0;
      for (std::size_t i = 1; i < s.x.size(); ++i) {
        const double xa = X(s.x[i - 1]), ya = Y(s.y[i - 1]), xb = X(s.x[i]), yb = Y(s.y[i]);
        const double L = std::hypot(xb - xa, yb - ya);
        if (s.style == Style::Line || std::fmod(run, 14.0) < 8.0) cv.segment(xa, ya, xb, yb, s.size, s.color);
        run += L;
      }
    } else {
      for (std::size_t i = 0; i < s.x.size(); ++i) draw_marker(cv, s, X(s.x[i]), Y(s.y[i]));
    }
  }
  cv.reset_clip();

  // Frame, ticks and labels.
  cv.rect(ax0, ay0, ax1, ay0 + 1, axis_grey);
  cv.rect(ax0, ay1, ax1 + 1, ay1 + 1, axis_grey);
  cv.rect(ax0, ay0, ax0 + 1, ay1, axis_grey);
  cv.rect(ax1, ay0, ax1 + 1, ay1, axis_grey);
  for (double v : xt) {
    const int px = static_cast<int>(std::lround(X(v)));
    cv.rect(px, ay1, px + 1, ay1 + 6, black);
    font.draw(cv, tick_label(v, xstep), px, ay1 + 8 + fs, fs - 2, black, 0.5);
  }
  for (double v : yt) {
    const int py = static_cast<int>(std::lround(Y(v)));
    cv.rect(ax0 - 6, py, ax0, py + 1, black);
    font.draw(cv, tick_label(v, ystep), ax0 - 9, py + 0.35 * fs, fs - 2, black, 1.0);
  }
  font.draw(cv, p.xlabel, 0.5 * (ax0 + ax1), ay1 + 2.6 * fs, fs, black, 0.5);
  font.draw(cv, p.ylabel, x0 + 1.2 * fs, 0.5 * (ay0 + ay1), fs, black, 0.5, true);
  font.draw(cv, p.title, 0.5 * (ax0 + ax1), y0 + 0.6 * top + 4, fs + 1, black, 0.5);

  // Legend (top right inside the axes).
  double ly = ay0 + 16;
  double lw = 0;
  for (const auto& s : p.series)
    if (!s.label.empty()) lw = std::max(lw, font.width(s.label, fs - 2));
  if (lw > 0) {
    const double lx = ax1 - lw - 44;
    int n = 0;
    for (const auto& s : p.series) n += s.label.empty() ? 0 : 1;
    cv.rect(static_cast<int>(lx) - 6, ay0 + 4, ax1 - 4, static_cast<int>(ay0 + 10 + n * 20), Color{255, 255, 255});
    cv.rect(static_cast<int>(lx) - 6, ay0 + 4, ax1 - 4, ay0 + 5, grid);
    for (const auto& s : p.series) {
      if (s.label.empty()) continue;
      if (s.style == Style::Line || s.style == Style::DashedLine)
        cv.segment(lx, ly - 4, lx + 22, ly - 4, s.size, s.color);
      else
        draw_marker(cv, s, lx + 11, ly - 4);
      font.draw(cv, s.label, lx + 30, ly + 1, fs - 2, black);
      ly += 20;
    }
  }
}

void write_to_vector(void* ctx, void* data, int size) {
  auto* v = static_cast<std::vector<unsigned char>*>(ctx);
  const auto* b = static_cast<const unsigned char*>(data);
  v->insert(v->end(), b, b + size);
}

}  // namespace

std::vector<double> nice_ticks(double lo, double hi, int target) {
  std::vector<double> t;
  if (!(hi > lo)) return t;
  const double raw = (hi - lo) / std::max(1, target);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * mag >= raw) {
      step = m * mag;
      break;
    }
  for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + 1e-9 * step; v += step) t.push_back(v);
  return t;
}

std::vector<unsigned char> render_png(const std::vector<Panel>& panels, int width, int height,
                                      const std::string& font_path, bool* font_ok) {
  Canvas cv(width, height);
  const Font font(font_path);
  if (font_ok) *font_ok = font.ok();
  const int n = static_cast<int>(panels.size());
  for (int i = 0; i < n; ++i) draw_panel(cv, font, panels[static_cast<std::size_t>(i)], i * width / n, 0, width / n, height);
  std::vector<unsigned char> png;
  stbi_write_png_to_func(write_to_vector, &png, width, height, 3, cv.pixels().data(), width * 3);
  return png;
}

}  // namespace vca::design::plot
