#include <vca/dynamics/plot_png.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <limits>
#include <stdexcept>

#include <stb_image_write.h>
#include <stb_truetype.h>

namespace vca::plot {

std::vector<double> nice_ticks(double lo, double hi, int target) {
  if (!(hi > lo)) return {lo};
  const double raw = (hi - lo) / std::max(1, target);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double r = raw / mag;
  const double step = (r < 1.5 ? 1 : r < 3 ? 2 : r < 7 ? 5 : 10) * mag;
  std::vector<double> t;
  for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + 1e-9 * step; v += step)
    t.push_back(std::abs(v) < 1e-12 * step ? 0.0 : v);
  return t;
}

int PlotFrame::to_px_x(double x) const {
  return left + static_cast<int>(std::lround((x - x0) / (x1 - x0) * (right - left)));
}
int PlotFrame::to_px_y(double y) const {
  return bottom - static_cast<int>(std::lround((y - y0) / (y1 - y0) * (bottom - top)));
}

namespace {

class Canvas {
 public:
  Canvas(int w, int h) : w_(w), h_(h), px_(static_cast<std::size_t>(w) * h * 3, 255) {}
  // Alpha-blend colour c with coverage a in [0, 1] at (x, y).
  void blend(int x, int y, Rgb c, double a) {
    if (x < 0 || y < 0 || x >= w_ || y >= h_ || a <= 0) return;
    a = std::min(a, 1.0);
    const std::size_t i = 3 * (static_cast<std::size_t>(y) * w_ + x);
    for (int k = 0; k < 3; ++k)
      px_[i + k] = static_cast<unsigned char>(std::lround(px_[i + k] * (1 - a) + c[k] * a));
  }
  void hline(int x0, int x1, int y, Rgb c) {
    for (int x = x0; x <= x1; ++x) blend(x, y, c, 1);
  }
  void vline(int x, int y0, int y1, Rgb c) {
    for (int y = y0; y <= y1; ++y) blend(x, y, c, 1);
  }
  // Anti-aliased thick segment: coverage from the distance of each pixel centre to the segment.
  void segment(double xa, double ya, double xb, double yb, Rgb c, double width, int clip_l,
               int clip_t, int clip_r, int clip_b) {
    const double r = 0.5 * width;
    const int x0 = std::max(clip_l, static_cast<int>(std::floor(std::min(xa, xb) - r - 1)));
    const int x1 = std::min(clip_r, static_cast<int>(std::ceil(std::max(xa, xb) + r + 1)));
    const int y0 = std::max(clip_t, static_cast<int>(std::floor(std::min(ya, yb) - r - 1)));
    const int y1 = std::min(clip_b, static_cast<int>(std::ceil(std::max(ya, yb) + r + 1)));
    const double dx = xb - xa, dy = yb - ya, L2 = dx * dx + dy * dy;
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        double s = L2 > 0 ? ((x - xa) * dx + (y - ya) * dy) / L2 : 0.0;
        s = std::clamp(s, 0.0, 1.0);
        const double ex = xa + s * dx - x, ey = ya + s * dy - y;
        const double d = std::sqrt(ex * ex + ey * ey);
        const double cov = std::clamp(r + 0.5 - d, 0.0, 1.0);
        if (cov > 0) cover(x, y, c, cov);
      }
  }
  // Coverage is accumulated per pixel as a maximum within one polyline, so joints do not darken.
  void begin_polyline() { cov_.assign(static_cast<std::size_t>(w_) * h_, 0.0f); }
  void end_polyline(Rgb c) {
    for (int y = 0; y < h_; ++y)
      for (int x = 0; x < w_; ++x) {
        const float a = cov_[static_cast<std::size_t>(y) * w_ + x];
        if (a > 0) blend(x, y, c, a);
      }
  }
  Image image() && { return {w_, h_, std::move(px_)}; }

 private:
  void cover(int x, int y, Rgb, double a) {
    float& v = cov_[static_cast<std::size_t>(y) * w_ + x];
    v = std::max(v, static_cast<float>(a));
  }
  int w_, h_;
  std::vector<unsigned char> px_;
  std::vector<float> cov_;
};

class Font {
 public:
  explicit Font(const std::string& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read font '" + file + "' (Debian: fonts-dejavu-core)");
    data_.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    if (!stbtt_InitFont(&info_, reinterpret_cast<const unsigned char*>(data_.data()), 0))
      throw std::runtime_error("cannot parse font '" + file + "'");
  }
  // Text as a coverage bitmap (w x h), baseline-aligned; ASCII/Latin-1 only.
  void raster(const std::string& s, double px, std::vector<float>& bmp, int& w, int& h) const {
    const float scale = stbtt_ScaleForPixelHeight(&info_, static_cast<float>(px));
    int asc = 0, desc = 0, gap = 0;
    stbtt_GetFontVMetrics(&info_, &asc, &desc, &gap);
    const int base = static_cast<int>(std::ceil(asc * scale));
    h = static_cast<int>(std::ceil((asc - desc) * scale)) + 1;
    w = static_cast<int>(std::ceil(width(s, px))) + 2;
    bmp.assign(static_cast<std::size_t>(w) * h, 0.0f);
    double xpos = 1;
    for (std::size_t i = 0; i < s.size(); ++i) {
      const int cp = static_cast<unsigned char>(s[i]);
      int adv = 0, lsb = 0;
      stbtt_GetCodepointHMetrics(&info_, cp, &adv, &lsb);
      int x0, y0, x1, y1;
      stbtt_GetCodepointBitmapBox(&info_, cp, scale, scale, &x0, &y0, &x1, &y1);
      const int gw = x1 - x0, gh = y1 - y0;
      if (gw > 0 && gh > 0) {
        std::vector<unsigned char> g(static_cast<std::size_t>(gw) * gh);
        stbtt_MakeCodepointBitmap(&info_, g.data(), gw, gh, gw, scale, scale, cp);
        const int ox = static_cast<int>(std::lround(xpos)) + x0, oy = base + y0;
        for (int yy = 0; yy < gh; ++yy)
          for (int xx = 0; xx < gw; ++xx) {
            const int X = ox + xx, Y = oy + yy;
            if (X >= 0 && X < w && Y >= 0 && Y < h) {
              float& v = bmp[static_cast<std::size_t>(Y) * w + X];
              v = std::min(1.0f, v + g[static_cast<std::size_t>(yy) * gw + xx] / 255.0f);
            }
          }
      }
      xpos += adv * scale;
      if (i + 1 < s.size())
        xpos += scale * stbtt_GetCodepointKernAdvance(&info_, cp, static_cast<unsigned char>(s[i + 1]));
    }
  }
  double width(const std::string& s, double px) const {
    const float scale = stbtt_ScaleForPixelHeight(&info_, static_cast<float>(px));
    double w = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      int adv = 0, lsb = 0;
      stbtt_GetCodepointHMetrics(&info_, static_cast<unsigned char>(s[i]), &adv, &lsb);
      w += adv * scale;
    }
    return w;
  }
  enum class Align { Left, Center, Right };
  // Draw text with its box's top at y; rotated 90 degrees counter-clockwise if @p vertical.
  void draw(Canvas& c, const std::string& s, double px, int x, int y, Align al, Rgb col,
            bool vertical = false) const {
    std::vector<float> bmp;
    int w = 0, h = 0;
    raster(s, px, bmp, w, h);
    if (!vertical) {
      const int x0 = al == Align::Left ? x : (al == Align::Center ? x - w / 2 : x - w);
      for (int yy = 0; yy < h; ++yy)
        for (int xx = 0; xx < w; ++xx) c.blend(x0 + xx, y + yy, col, bmp[static_cast<std::size_t>(yy) * w + xx]);
    } else {
      // Rotated: text runs bottom to top, centred on y; x is the left edge of the rotated box.
      const int y0 = y + w / 2;
      for (int yy = 0; yy < h; ++yy)
        for (int xx = 0; xx < w; ++xx) c.blend(x + yy, y0 - xx, col, bmp[static_cast<std::size_t>(yy) * w + xx]);
    }
  }

 private:
  std::vector<char> data_;
  stbtt_fontinfo info_{};
};

std::string tick_label(double v, double step) {
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  char buf[64];
  if (std::abs(v) >= 1e6 || (std::abs(v) < 1e-3 && v != 0))
    std::snprintf(buf, sizeof buf, "%.3g", v);
  else
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

// Reduce a long series to at most ~4 points per pixel column (first, min, max, last), which keeps
// the drawn envelope exact while bounding the drawing cost.
void decimate(const Series& s, const PlotFrame& f, std::vector<double>& xs, std::vector<double>& ys) {
  const std::size_t n = std::min(s.x.size(), s.y.size());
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
    std::size_t idx[4] = {i, std::min(imin, imax), std::max(imin, imax), j - 1};
    for (std::size_t k = 0; k < 4; ++k)
      if (k == 0 || idx[k] != idx[k - 1]) {
        xs.push_back(s.x[idx[k]]);
        ys.push_back(s.y[idx[k]]);
      }
    i = j;
  }
}

}  // namespace

Image render(const LinePlot& plot, PlotFrame* frame_out) {
  const Font font(plot.font);
  Canvas cv(plot.width, plot.height);
  const Rgb black{0, 0, 0}, grid{225, 225, 225}, grey{90, 90, 90};
  const double fs = std::max(11.0, plot.height / 40.0);  // tick label size [px]

  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  for (const auto& s : plot.series)
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      x0 = std::min(x0, s.x[i]), x1 = std::max(x1, s.x[i]);
      y0 = std::min(y0, s.y[i]), y1 = std::max(y1, s.y[i]);
    }
  if (!std::isfinite(x0)) x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  if (!(x1 > x0)) x1 = x0 + 1;
  if (!(y1 > y0)) {
    const double d = std::max(1e-12, std::abs(y0) * 0.05 + 1e-9);
    y0 -= d, y1 += d;
  }
  const double pad = 0.05 * (y1 - y0);
  y0 -= pad, y1 += pad;
  const auto yt = nice_ticks(y0, y1, 6), xt = nice_ticks(x0, x1, 8);
  const double ystep = yt.size() > 1 ? yt[1] - yt[0] : 1.0, xstep = xt.size() > 1 ? xt[1] - xt[0] : 1.0;

  double ylab_w = 0;
  for (double v : yt) ylab_w = std::max(ylab_w, font.width(tick_label(v, ystep), fs));
  PlotFrame f{static_cast<int>(ylab_w + 2.6 * fs + 14), static_cast<int>(2.6 * fs),
              plot.width - static_cast<int>(1.5 * fs), plot.height - static_cast<int>(3.4 * fs),
              x0, x1, y0, y1};

  // Grid, ticks and tick labels.
  for (double v : yt) {
    if (v < y0 || v > y1) continue;
    const int py = f.to_px_y(v);
    cv.hline(f.left, f.right, py, grid);
    cv.hline(f.left - 5, f.left, py, black);
    font.draw(cv, tick_label(v, ystep), fs, f.left - 8, py - static_cast<int>(0.6 * fs), Font::Align::Right, black);
  }
  for (double v : xt) {
    if (v < x0 || v > x1) continue;
    const int px = f.to_px_x(v);
    cv.vline(px, f.top, f.bottom, grid);
    cv.vline(px, f.bottom, f.bottom + 5, black);
    font.draw(cv, tick_label(v, xstep), fs, px, f.bottom + 8, Font::Align::Center, black);
  }
  // Data, clipped to the plot area.
  for (const auto& s : plot.series) {
    std::vector<double> xs, ys;
    decimate(s, f, xs, ys);
    cv.begin_polyline();
    auto X = [&](double x) { return f.left + (x - x0) / (x1 - x0) * (f.right - f.left); };
    auto Y = [&](double y) { return f.bottom - (y - y0) / (y1 - y0) * (f.bottom - f.top); };
    double dash_pos = 0;
    for (std::size_t i = 1; i < xs.size(); ++i) {
      if (!std::isfinite(ys[i - 1]) || !std::isfinite(ys[i])) continue;
      const double xa = X(xs[i - 1]), ya = Y(ys[i - 1]), xb = X(xs[i]), yb = Y(ys[i]);
      const double len = std::hypot(xb - xa, yb - ya);
      if (s.dashed) {
        // 10 px on, 6 px off along the path.
        const double on = 10, period = 16;
        double a = 0;
        while (a < len) {
          const double ph = std::fmod(dash_pos + a, period);
          const double run = ph < on ? std::min(on - ph, len - a) : std::min(period - ph, len - a);
          if (ph < on) {
            const double s0 = a / len, s1 = (a + run) / len;
            cv.segment(xa + s0 * (xb - xa), ya + s0 * (yb - ya), xa + s1 * (xb - xa), ya + s1 * (yb - ya),
                       s.color, s.width_px, f.left, f.top, f.right, f.bottom);
          }
          a += std::max(run, 1e-6);
        }
        dash_pos += len;
      } else {
        cv.segment(xa, ya, xb, yb, s.color, s.width_px, f.left, f.top, f.right, f.bottom);
      }
    }
    cv.end_polyline(s.color);
  }
  // Frame, labels, title.
  cv.hline(f.left, f.right, f.top, black);
  cv.hline(f.left, f.right, f.bottom, black);
  cv.vline(f.left, f.top, f.bottom, black);
  cv.vline(f.right, f.top, f.bottom, black);
  font.draw(cv, plot.title, 1.25 * fs, (f.left + f.right) / 2, static_cast<int>(0.6 * fs), Font::Align::Center, black);
  font.draw(cv, plot.xlabel, fs * 1.1, (f.left + f.right) / 2, f.bottom + static_cast<int>(1.9 * fs), Font::Align::Center, black);
  font.draw(cv, plot.ylabel, fs * 1.1, 4, (f.top + f.bottom) / 2, Font::Align::Left, black, true);
  // Legend (top right, inside the plot area).
  int ly = f.top + 8;
  double lw = 0;
  int entries = 0;
  for (const auto& s : plot.series)
    if (!s.name.empty()) lw = std::max(lw, font.width(s.name, fs)), ++entries;
  if (entries > 0) {
    const int bx1 = f.right - 8, bx0 = bx1 - static_cast<int>(lw) - 48;
    const int by1 = ly + entries * static_cast<int>(1.4 * fs) + 6;
    for (int y = ly - 4; y <= by1; ++y)
      for (int x = bx0; x <= bx1; ++x) cv.blend(x, y, {255, 255, 255}, 0.9);
    cv.hline(bx0, bx1, ly - 4, grey), cv.hline(bx0, bx1, by1, grey);
    cv.vline(bx0, ly - 4, by1, grey), cv.vline(bx1, ly - 4, by1, grey);
    for (const auto& s : plot.series) {
      if (s.name.empty()) continue;
      const int cy = ly + static_cast<int>(0.7 * fs);
      cv.begin_polyline();
      cv.segment(bx0 + 6, cy, bx0 + 36, cy, s.color, s.width_px, 0, 0, plot.width - 1, plot.height - 1);
      cv.end_polyline(s.color);
      font.draw(cv, s.name, fs, bx0 + 42, ly, Font::Align::Left, black);
      ly += static_cast<int>(1.4 * fs);
    }
  }
  if (frame_out) *frame_out = f;
  return std::move(cv).image();
}

std::vector<unsigned char> encode_png(const Image& img) {
  std::vector<unsigned char> out;
  auto sink = [](void* ctx, void* data, int size) {
    auto* v = static_cast<std::vector<unsigned char>*>(ctx);
    const auto* b = static_cast<const unsigned char*>(data);
    v->insert(v->end(), b, b + size);
  };
  if (!stbi_write_png_to_func(sink, &out, img.width, img.height, 3, img.rgb.data(), img.width * 3))
    throw std::runtime_error("PNG encoding failed");
  return out;
}

void write_png(const LinePlot& plot, const std::filesystem::path& file) {
  const auto bytes = encode_png(render(plot));
  std::ofstream out(file, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write '" + file.string() + "'");
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

}  // namespace vca::plot
