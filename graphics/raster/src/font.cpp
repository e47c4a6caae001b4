#include <vca/raster/font.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include <stb_truetype.h>

namespace vca::raster {

namespace {
constexpr int kPad = 2;  // empty canvas border [px]
}  // namespace

std::vector<int> decode_utf8(std::string_view s) {
  std::vector<int> out;
  std::size_t i = 0;
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    int n = 0, cp = 0;
    if (c < 0x80) {
      cp = c;
    } else if ((c & 0xe0) == 0xc0) {
      n = 1, cp = c & 0x1f;
    } else if ((c & 0xf0) == 0xe0) {
      n = 2, cp = c & 0x0f;
    } else if ((c & 0xf8) == 0xf0) {
      n = 3, cp = c & 0x07;
    } else {
      out.push_back(0xfffd);
      ++i;
      continue;
    }
    bool ok = i + n < s.size();
    for (int k = 1; ok && k <= n; ++k) {
      const auto d = static_cast<unsigned char>(s[i + k]);
      ok = (d & 0xc0) == 0x80;
      cp = (cp << 6) | (d & 0x3f);
    }
    if (!ok) {
      out.push_back(0xfffd);
      ++i;
      continue;
    }
    out.push_back(cp);
    i += static_cast<std::size_t>(n) + 1;
  }
  return out;
}

struct Font::Impl {
  std::vector<unsigned char> data;
  stbtt_fontinfo info{};

  float scale(double px) const { return stbtt_ScaleForPixelHeight(&info, static_cast<float>(px)); }

  /// Glyphs rasterised into a horizontal alpha canvas; origin (ox, oy) is the pen start on
  /// the baseline inside the canvas.
  struct Canvas {
    int w = 0, h = 0;
    double ox = 0, oy = 0;
    std::vector<unsigned char> alpha;
  };
  Canvas rasterise(const Font& font, std::string_view text, double px, double frac_x) const;
};

Font::Font(const std::string& path) : impl_(std::make_unique<Impl>()) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("font " + path + " not found (Debian package fonts-dejavu-core)");
  impl_->data.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  const int offset = impl_->data.empty() ? -1 : stbtt_GetFontOffsetForIndex(impl_->data.data(), 0);
  if (offset < 0 || !stbtt_InitFont(&impl_->info, impl_->data.data(), offset))
    throw std::runtime_error("font " + path + " is not a TrueType font");
}

Font::~Font() = default;
Font::Font(Font&&) noexcept = default;
Font& Font::operator=(Font&&) noexcept = default;

double Font::ascent(double px) const {
  int a = 0, d = 0, g = 0;
  stbtt_GetFontVMetrics(&impl_->info, &a, &d, &g);
  return a * impl_->scale(px);
}

double Font::descent(double px) const {
  int a = 0, d = 0, g = 0;
  stbtt_GetFontVMetrics(&impl_->info, &a, &d, &g);
  return -d * impl_->scale(px);
}

double Font::width(std::string_view text, double px) const {
  const float scale = impl_->scale(px);
  const stbtt_fontinfo* info = &impl_->info;
  double w = 0;
  int prev = 0;
  for (int cp : decode_utf8(text)) {
    const int g = stbtt_FindGlyphIndex(info, cp);
    if (prev) w += scale * stbtt_GetGlyphKernAdvance(info, prev, g);
    int adv = 0, lsb = 0;
    stbtt_GetGlyphHMetrics(info, g, &adv, &lsb);
    w += scale * adv;
    prev = g;
  }
  return w;
}

// Each glyph is rasterised at its sub-pixel pen position (stbtt's shift_x) so that spacing is
// exact; overlapping glyph boxes are combined with max() of coverage.
Font::Impl::Canvas Font::Impl::rasterise(const Font& font, std::string_view text, double px, double frac_x) const {
  const float sc = scale(px);
  Canvas c;
  const int pad = kPad;
  c.ox = pad + frac_x;
  c.oy = std::ceil(font.ascent(px)) + pad;
  c.w = static_cast<int>(std::ceil(font.width(text, px) + 2 * pad + 2 + frac_x));
  c.h = static_cast<int>(std::ceil(font.ascent(px) + font.descent(px))) + 2 * pad + 1;
  c.alpha.assign(static_cast<std::size_t>(c.w) * c.h, 0);
  double pen = c.ox;
  int prev = 0;
  std::vector<unsigned char> glyph;
  for (int cp : decode_utf8(text)) {
    const int g = stbtt_FindGlyphIndex(&info, cp);
    if (prev) pen += sc * stbtt_GetGlyphKernAdvance(&info, prev, g);
    const double base = std::floor(pen);
    const auto shift = static_cast<float>(pen - base);
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    stbtt_GetGlyphBitmapBoxSubpixel(&info, g, sc, sc, shift, 0.0f, &x0, &y0, &x1, &y1);
    const int gw = x1 - x0, gh = y1 - y0;
    if (gw > 0 && gh > 0) {
      glyph.assign(static_cast<std::size_t>(gw) * gh, 0);
      stbtt_MakeGlyphBitmapSubpixel(&info, glyph.data(), gw, gh, gw, sc, sc, shift, 0.0f, g);
      for (int v = 0; v < gh; ++v)
        for (int u = 0; u < gw; ++u) {
          const int X = static_cast<int>(base) + x0 + u, Y = static_cast<int>(c.oy) + y0 + v;
          if (X < 0 || Y < 0 || X >= c.w || Y >= c.h) continue;
          auto& dst = c.alpha[static_cast<std::size_t>(Y) * c.w + X];
          dst = std::max(dst, glyph[static_cast<std::size_t>(v) * gw + u]);
        }
    }
    int adv = 0, lsb = 0;
    stbtt_GetGlyphHMetrics(&info, g, &adv, &lsb);
    pen += sc * adv;
    prev = g;
  }
  return c;
}

void Font::draw(Image& img, double x, double y, std::string_view text, double px, Rgb8 colour,
                Align align) const {
  if (align != Align::Left) x -= width(text, px) * (align == Align::Center ? 0.5 : 1.0);
  const double fx = std::floor(x);
  const Impl::Canvas c = impl_->rasterise(*this, text, px, x - fx);
  const int X0 = static_cast<int>(fx) - kPad;  // canvas pen start c.ox = kPad + (x - fx)
  const int Y0 = static_cast<int>(std::lround(y)) - static_cast<int>(c.oy);
  for (int v = 0; v < c.h; ++v)
    for (int u = 0; u < c.w; ++u) blend(img, X0 + u, Y0 + v, colour, c.alpha[static_cast<std::size_t>(v) * c.w + u]);
}

void Font::draw_up(Image& img, double x, double y, std::string_view text, double px, Rgb8 colour,
                   Align align) const {
  if (align != Align::Left) y += width(text, px) * (align == Align::Center ? 0.5 : 1.0);
  // Canvas pixel (u, v) -> image pixel (X0 + v, Y0 - u): the text's "up" points to -x, and a
  // point U along the canvas lands at image Y = Y0 + 1 - U. The pen starts at U = ox = kPad +
  // (ceil(y) - y), so Y0 = ceil(y) + kPad - 1 puts it at Y = y (sub-pixel along the text).
  const double cy = std::ceil(y);
  const Impl::Canvas c = impl_->rasterise(*this, text, px, cy - y);
  const int X0 = static_cast<int>(std::lround(x)) - static_cast<int>(c.oy);
  const int Y0 = static_cast<int>(cy) + kPad - 1;
  for (int v = 0; v < c.h; ++v)
    for (int u = 0; u < c.w; ++u) blend(img, X0 + v, Y0 - u, colour, c.alpha[static_cast<std::size_t>(v) * c.w + u]);
}

}  // namespace vca::raster
