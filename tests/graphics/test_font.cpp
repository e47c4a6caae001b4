// Text: metrics against the font's own tables (DejaVu Sans: hhea ascender 1901, descender -483),
// UTF-8 decoding, and glyph placement at known pixels: "I" of DejaVu Sans is a solid rectangle,
// so its outline box (read with stb_truetype directly, the reference) predicts which pixels are
// fully covered (exact colour) and which are untouched, horizontally and rotated, for each
// alignment; sub-pixel pen positions move the ink by the fraction.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include <stb_truetype.h>

#include <vca/raster/font.hpp>

using namespace vca::raster;

namespace {

struct Reference {
  std::vector<unsigned char> data;
  stbtt_fontinfo info{};
  Reference() {
    std::ifstream in(kDejaVuSans, std::ios::binary);
    data.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    if (data.empty() || !stbtt_InitFont(&info, data.data(), 0)) throw std::runtime_error("no DejaVu Sans");
  }
  double scale(double px) const { return stbtt_ScaleForPixelHeight(&info, static_cast<float>(px)); }
  double advance(int cp, double px) const {
    int adv = 0, lsb = 0;
    stbtt_GetCodepointHMetrics(&info, cp, &adv, &lsb);
    return adv * scale(px);
  }
  double kern(int a, int b, double px) const { return stbtt_GetCodepointKernAdvance(&info, a, b) * scale(px); }
  /// Outline box of a glyph in pixels relative to the pen on the baseline, y up.
  std::array<double, 4> box(int cp, double px) const {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    stbtt_GetCodepointBox(&info, cp, &x0, &y0, &x1, &y1);
    const double s = scale(px);
    return {x0 * s, y0 * s, x1 * s, y1 * s};
  }
};

const Reference& ref() {
  static const Reference r;
  return r;
}
const Font& font() {
  static const Font f(kDejaVuSans);
  return f;
}

constexpr Rgb8 kBlack{0, 0, 0}, kWhite{255, 255, 255};

// Pixels fully inside [x0, x1] x [y0, y1] (image coordinates) must be @p ink, pixels entirely
// outside it by 0.05 px untouched (@p paper).
void expect_rectangle(const Image& img, double x0, double y0, double x1, double y1, Rgb8 ink, Rgb8 paper) {
  int inside = 0, wrong_inside = 0, wrong_outside = 0;
  constexpr double e = 0.05;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const Rgb8 c = img.at(x, y);
      if (x >= x0 + e && x + 1 <= x1 - e && y >= y0 + e && y + 1 <= y1 - e) {
        ++inside;
        wrong_inside += std::abs(c.r - ink.r) > 1 || std::abs(c.g - ink.g) > 1 || std::abs(c.b - ink.b) > 1;
      } else if (x + 1 <= x0 - e || x >= x1 + e || y + 1 <= y0 - e || y >= y1 + e) {
        wrong_outside += !(c == paper);
      }
    }
  EXPECT_GT(inside, 20);
  EXPECT_EQ(wrong_inside, 0);
  EXPECT_EQ(wrong_outside, 0);
}

// Ink-weighted centroid (x, y) of the darkening of a white image.
std::array<double, 3> ink_centroid(const Image& img) {
  double sx = 0, sy = 0, s = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const double w = 255.0 - img.at(x, y).r;
      sx += w * (x + 0.5), sy += w * (y + 0.5), s += w;
    }
  return {sx / s, sy / s, s};
}

}  // namespace

TEST(Font, MetricsFollowTheFontTables) {
  for (double px : {10.0, 24.0, 37.5}) {
    EXPECT_NEAR(font().ascent(px) + font().descent(px), px, 1e-4 * px);  // pixel height = ascent - descender
    EXPECT_NEAR(font().ascent(px) / px, 1901.0 / 2384.0, 1e-6);
  }
  // Widths sum float scale x advance: single-precision rounding.
  EXPECT_NEAR(font().width("I", 64), ref().advance('I', 64), 1e-6);
  EXPECT_NEAR(font().width("Hello", 48), 2 * font().width("Hello", 24), 1e-4);
  EXPECT_NEAR(font().width("AV", 40), ref().advance('A', 40) + ref().advance('V', 40) + ref().kern('A', 'V', 40), 1e-5);
  EXPECT_NEAR(font().width("µ", 20), ref().advance(0xb5, 20), 1e-6);  // UTF-8 C2 B5
  EXPECT_EQ(font().width("", 20), 0.0);
}

TEST(Font, DecodesUtf8) {
  EXPECT_EQ(decode_utf8("a\xc3\xa9\xe2\x82\xac\xf0\x9f\x98\x80"), (std::vector<int>{'a', 0xe9, 0x20ac, 0x1f600}));
  EXPECT_EQ(decode_utf8("\xff" "b"), (std::vector<int>{0xfffd, 'b'}));
  EXPECT_EQ(decode_utf8("\xe2\x82"), (std::vector<int>{0xfffd, 0xfffd}));  // truncated, then a lone continuation
  EXPECT_EQ(decode_utf8("\xc3(" ), (std::vector<int>{0xfffd, '('}));
}

TEST(Font, HorizontalGlyphAtKnownPixels) {
  const double px = 64, x = 30, y = 100;
  const auto b = ref().box('I', px);
  const double w = ref().advance('I', px);
  for (auto [align, shift] : {std::pair{Align::Left, 0.0}, {Align::Center, -0.5 * w}, {Align::Right, -w}}) {
    Image img(120, 130);
    font().draw(img, x, y, "I", px, kBlack, align);
    // Baseline at row boundary y, glyph y up.
    expect_rectangle(img, x + shift + b[0], y - b[3], x + shift + b[2], y - b[1], kBlack, kWhite);
  }
}

TEST(Font, RotatedGlyphAtKnownPixels) {
  const double px = 64, x = 100, y = 90;
  const auto b = ref().box('I', px);
  const double w = ref().advance('I', px);
  for (auto [align, shift] : {std::pair{Align::Left, 0.0}, {Align::Center, 0.5 * w}, {Align::Right, w}}) {
    Image img(130, 120);
    font().draw_up(img, x, y, "I", px, kBlack, align);
    // Reading upwards: along the text = -y, the glyph's up = -x; the baseline is column x.
    expect_rectangle(img, x - b[3], y + shift - b[2], x - b[1], y + shift - b[0], kBlack, kWhite);
  }
}

TEST(Font, SubPixelPenPositions) {
  for (double frac : {0.25, 0.5, 0.75}) {
    Image a(80, 60), b(80, 60), c(60, 80), d(60, 80);
    font().draw(a, 20.0, 45.0, "Il", 30, kBlack);
    font().draw(b, 20.0 + frac, 45.0, "Il", 30, kBlack);
    font().draw_up(c, 45.0, 60.0, "Il", 30, kBlack, Align::Left);
    font().draw_up(d, 45.0, 60.0 - frac, "Il", 30, kBlack, Align::Left);
    const auto ca = ink_centroid(a), cb = ink_centroid(b), cc = ink_centroid(c), cd = ink_centroid(d);
    EXPECT_NEAR(cb[0] - ca[0], frac, 0.02);
    EXPECT_NEAR(cb[1], ca[1], 0.01);  // across the text: unmoved (anti-aliasing varies a little)
    EXPECT_NEAR(cb[2], ca[2], 0.01 * ca[2]);  // same amount of ink
    EXPECT_NEAR(cd[1] - cc[1], -frac, 0.02);
    EXPECT_NEAR(cd[0], cc[0], 0.01);
  }
}

TEST(Font, BlendsItsColourOverTheBackground) {
  const Rgb8 blue{0, 0, 255}, red{255, 0, 0};
  Image img(120, 130, blue);
  const double px = 64, x = 30.3, y = 100;
  font().draw(img, x, y, "I", px, red);
  const auto b = ref().box('I', px);
  expect_rectangle(img, x + b[0], y - b[3], x + b[2], y - b[1], red, blue);
  int edge = 0;
  for (int yy = 0; yy < img.height; ++yy)
    for (int xx = 0; xx < img.width; ++xx) {
      const Rgb8 c = img.at(xx, yy);
      EXPECT_EQ(c.g, 0);
      EXPECT_NEAR(c.r + c.b, 255, 1);  // a mix of the two, nothing else
      edge += c.r > 0 && c.r < 255;
    }
  EXPECT_GT(edge, 10);  // x = 30.3: partly covered columns at both sides
}

TEST(Font, MissingOrInvalidFileThrows) {
  try {
    Font f("/nonexistent/font.ttf");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/font.ttf"), std::string::npos);
  }
  const std::string text = ::testing::TempDir() + "/not_a_font.ttf";
  std::ofstream(text) << "this is not a TrueType font at all, just text";
  EXPECT_THROW(Font f(text), std::runtime_error);
}
