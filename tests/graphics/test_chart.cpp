// Charts at known pixels: data mapped through the frame (x0 at the centre of column left),
// lines and markers in their exact colour where fully covered, clipping to the plot area,
// dashes of 10 px on / 6 px off, markers of each style, the legend box and its samples, fixed
// and automatic ranges, panels side by side, text on or (font missing) off, bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include <vca/common/error.hpp>
#include <vca/plot/chart.hpp>

using namespace vca::plot;
using vca::raster::Image;
using vca::raster::Rgb8;

namespace {

constexpr Rgb8 kRed{200, 0, 0}, kBlue{0, 0, 200}, kGreen{0, 160, 0}, kOrange{255, 127, 14}, kWhite{255, 255, 255};

Figure one(Panel p, int w = 800, int h = 500) {
  Figure f;
  f.panels = {std::move(p)};
  f.width = w, f.height = h;
  return f;
}

// Pixels of colour c in [x0, x1) x [y0, y1).
int count(const Image& img, Rgb8 c, int x0, int y0, int x1, int y1) {
  int n = 0;
  for (int y = std::max(0, y0); y < std::min(img.height, y1); ++y)
    for (int x = std::max(0, x0); x < std::min(img.width, x1); ++x) n += img.at(x, y) == c;
  return n;
}
int count(const Image& img, Rgb8 c) { return count(img, c, 0, 0, img.width, img.height); }
int dark(const Image& img, int x0, int y0, int x1, int y1) {
  int n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) n += img.at(x, y).r < 100 && img.at(x, y).g < 100;
  return n;
}
// Alpha blend of c over white at opacity a, as raster::blend rounds it.
Rgb8 over_white(Rgb8 c, double a) {
  const int w = static_cast<int>(std::lround(a * 255));
  auto ch = [w](int v) { return static_cast<std::uint8_t>((255 * (255 - w) + v * w + 127) / 255); };
  return {ch(c.r), ch(c.g), ch(c.b)};
}

}  // namespace

TEST(Chart, LinesThroughTheFrame) {
  Panel p{"Title", "time [s]", "x [mm]", {}};
  p.series.push_back({"flat", {0.0, 1.0}, {0.5, 0.5}, kRed, 3.0, Style::Line});
  p.series.push_back({"", {0.0, 1.0}, {0.0, 1.0}, kBlue, 3.0, Style::Line});
  const auto r = render(one(p));
  ASSERT_EQ(r.frames.size(), 1u);
  const PlotFrame& f = r.frames[0];
  EXPECT_EQ(r.image.width, 800);
  EXPECT_EQ(r.image.height, 500);
  EXPECT_TRUE(r.text);
  // 5 % margins at each end of the data range.
  EXPECT_DOUBLE_EQ(f.x0, -0.05);
  EXPECT_DOUBLE_EQ(f.x1, 1.05);
  EXPECT_DOUBLE_EQ(f.y0, -0.05);
  EXPECT_DOUBLE_EQ(f.y1, 1.05);
  EXPECT_DOUBLE_EQ(f.x_of(f.x0), f.left + 0.5);
  EXPECT_DOUBLE_EQ(f.y_of(f.y1), f.top + 0.5);
  // Width 3: the pixel holding a point of the line is fully covered.
  EXPECT_EQ(r.image.at(f.to_px_x(0.8), f.to_px_y(0.5)), kRed);
  EXPECT_EQ(r.image.at(f.to_px_x(0.25), f.to_px_y(0.25)), kBlue);
  EXPECT_EQ(r.image.at(f.to_px_x(0.25), f.to_px_y(0.5) + 3), kWhite);  // 2.5 px off the red line's axis
  // The frame is black; title and tick labels put dark pixels above and below it.
  EXPECT_EQ(r.image.at(f.left, (f.top + f.bottom) / 2), (Rgb8{0, 0, 0}));
  EXPECT_GT(dark(r.image, 0, 0, r.image.width, f.top - 2), 50);
  EXPECT_GT(dark(r.image, f.left, f.bottom + 6, f.right, f.bottom + 40), 50);
  EXPECT_GT(dark(r.image, 0, f.top, f.left - 10, f.bottom), 100);  // y tick labels and the rotated y label
}

TEST(Chart, FixedRangesClipTheData) {
  Panel p;
  p.x_range = Range{0, 10};
  p.y_range = Range{-1, 1};
  p.series.push_back({"", {5, 5}, {-5, 5}, kRed, 4.0, Style::Line});         // crosses the whole plot
  p.series.push_back({"", {20}, {0}, kBlue, 6.0, Style::Disc});              // outside
  p.series.push_back({"", {10}, {1}, kGreen, 6.0, Style::Disc});             // on the corner
  const auto r = render(one(p));
  const PlotFrame& f = r.frames[0];
  EXPECT_EQ(f.x0, 0.0);
  EXPECT_EQ(f.x1, 10.0);
  EXPECT_EQ(f.y0, -1.0);
  EXPECT_EQ(f.y1, 1.0);
  const int inside = count(r.image, kRed, f.left, f.top, f.right + 1, f.bottom + 1);
  EXPECT_GE(inside, 3 * (f.bottom - f.top - 4));
  EXPECT_EQ(count(r.image, kRed), inside);
  EXPECT_EQ(count(r.image, kBlue), 0);
  EXPECT_GT(count(r.image, kGreen, f.right - 7, f.top, f.right + 1, f.top + 7), 5);  // a quarter disc
  EXPECT_EQ(count(r.image, kGreen, f.right + 1, 0, r.image.width, r.image.height), 0);
  EXPECT_EQ(count(r.image, kGreen, 0, 0, r.image.width, f.top), 0);
}

TEST(Chart, MarkersOfEachStyle) {
  Panel p;
  p.x_range = Range{0, 10};
  p.y_range = Range{0, 10};  // ticks at steps >= 1: the markers at x.5 sit between grid lines
  p.series.push_back({"", {1.5}, {5.5}, kRed, 6.0, Style::Disc});
  p.series.push_back({"", {3.5}, {5.5}, kBlue, 5.0, Style::Square});
  p.series.push_back({"", {5.5}, {5.5}, kGreen, 7.0, Style::Cross});
  p.series.push_back({"", {7.5}, {5.5}, kOrange, 3.0, Style::Dots});
  const auto r = render(one(p));
  const PlotFrame& f = r.frames[0];
  const Image& im = r.image;
  const int y = f.to_px_y(5.5);
  // Disc of radius 6: opaque where pixel centres are within 5.5 px of its centre, untouched
  // beyond 6.5 px (the point lies anywhere in pixel (xd, y)).
  const int xd = f.to_px_x(1.5);
  EXPECT_EQ(im.at(xd, y), kRed);
  EXPECT_EQ(im.at(xd + 3, y + 3), kRed);   // <= 4.95 px
  EXPECT_EQ(im.at(xd + 8, y), kWhite);     // >= 7.5 px
  EXPECT_EQ(im.at(xd + 6, y + 6), kWhite);  // >= 7.8 px
  // Square of half side 5 around the continuous point (x_of, y_of).
  const double X = f.x_of(3.5), Y = f.y_of(5.5);
  const int xs = f.to_px_x(3.5);
  EXPECT_EQ(im.at(xs + 4, y + 4), kBlue);
  EXPECT_EQ(im.at(xs - 4, y - 4), kBlue);
  EXPECT_EQ(im.at(static_cast<int>(std::ceil(X + 5)), y), kWhite);
  EXPECT_EQ(im.at(xs, static_cast<int>(std::floor(Y - 6))), kWhite);
  const int full = count(im, kBlue, xs - 8, y - 8, xs + 9, y + 9);  // 10 x 10 px: 9 or 10 full per row
  EXPECT_GE(full, 81);
  EXPECT_LE(full, 100);
  // Cross: arms along the diagonals, nothing between them on the axes.
  const int xc = f.to_px_x(5.5);
  EXPECT_EQ(im.at(xc, y), kGreen);
  EXPECT_EQ(im.at(xc + 4, y + 4), kGreen);
  EXPECT_EQ(im.at(xc - 4, y + 4), kGreen);
  EXPECT_EQ(im.at(xc + 6, y), kWhite);
  EXPECT_EQ(im.at(xc, y - 6), kWhite);
  // Dots: 80 % opaque.
  EXPECT_EQ(im.at(f.to_px_x(7.5), y), over_white(kOrange, 0.8));
}

TEST(Chart, DashesAlongThePath) {
  Panel p;
  p.x_range = Range{0, 1};
  p.y_range = Range{0, 1};
  p.series.push_back({"", {0.0, 0.3, 1.0}, {0.55, 0.55, 0.55}, kRed, 2.0, Style::Dashed});  // two collinear segments
  const auto r = render(one(p, 900, 400));
  const PlotFrame& f = r.frames[0];
  const int y = f.to_px_y(0.55);
  std::vector<int> starts, lengths;
  int run = 0;
  for (int x = f.left + 1; x < f.right; ++x) {
    const bool on = r.image.at(x, y).g < 128;
    if (on && run == 0) starts.push_back(x);
    if (on) ++run;
    if (!on && run > 0) lengths.push_back(run), run = 0;
  }
  ASSERT_GT(starts.size(), 30u);
  // Period 16 px across the joint of the segments; each dash 10 px plus a half-width cap at each end.
  const double period = double(starts.back() - starts.front()) / double(starts.size() - 1);
  EXPECT_NEAR(period, 16.0, 0.1);
  for (std::size_t i = 1; i + 1 < lengths.size(); ++i) EXPECT_NEAR(lengths[i], 12, 1) << i;
}

TEST(Chart, NonFinitePointsBreakTheLine) {
  Panel p;
  p.x_range = Range{0, 4};
  p.y_range = Range{0, 2};
  p.series.push_back({"", {0, 1, 2, 3, 4}, {1, 1, NAN, 1, 1}, kRed, 3.0, Style::Line});
  const auto r = render(one(p));
  const PlotFrame& f = r.frames[0];
  const int y = f.to_px_y(1.0);
  EXPECT_EQ(r.image.at(f.to_px_x(0.5), y), kRed);
  EXPECT_EQ(r.image.at(f.to_px_x(3.5), y), kRed);
  EXPECT_NE(r.image.at(f.to_px_x(1.5), y), kRed);
  EXPECT_NE(r.image.at(f.to_px_x(2.5), y), kRed);
}

TEST(Chart, LegendBoxWithSamples) {
  for (LegendPlace place : {LegendPlace::TopRight, LegendPlace::BottomLeft}) {
    Panel p;
    p.legend = place;
    p.x_range = Range{0, 1};
    p.y_range = Range{0, 1};
    p.series.push_back({"a line", {0.0, 1.0}, {0.1, 0.1}, kRed, 3.0, Style::Line});
    p.series.push_back({"", {0.0, 1.0}, {0.9, 0.9}, kGreen, 3.0, Style::Line});  // no entry
    p.series.push_back({"squares", {0.5}, {0.5}, kBlue, 5.0, Style::Square});
    const auto r = render(one(p));
    const PlotFrame& f = r.frames[0];
    const auto [bx0, by0, bx1, by1] = f.legend;
    ASSERT_LT(bx0, bx1);
    // Inside the plot area, in the asked corner.
    EXPECT_GT(bx0, f.left);
    EXPECT_LT(bx1, f.right);
    EXPECT_GT(by0, f.top);
    EXPECT_LT(by1, f.bottom);
    if (place == LegendPlace::TopRight) {
      EXPECT_GT(bx0, (f.left + f.right) / 2);
      EXPECT_LT(by1, (f.top + f.bottom) / 2);
    } else {
      EXPECT_LT(bx1, (f.left + f.right) / 2);
      EXPECT_GT(by0, (f.top + f.bottom) / 2);
    }
    EXPECT_EQ(r.image.at(bx0, (by0 + by1) / 2), (Rgb8{90, 90, 90}));  // grey edge
    // Two entries (the unnamed series has none): a line sample in the upper half, a square in
    // the lower one, both in the left part of the box; names (dark text) to their right.
    const int ym = (by0 + by1) / 2;
    EXPECT_GT(count(r.image, kRed, bx0, by0, bx0 + 40, ym), 40);
    EXPECT_GT(count(r.image, kBlue, bx0, ym, bx0 + 40, by1), 40);
    EXPECT_EQ(count(r.image, kGreen, bx0, by0, bx1, by1), 0);
    EXPECT_GT(dark(r.image, bx0 + 40, by0, bx1, ym), 30);
    EXPECT_GT(dark(r.image, bx0 + 40, ym, bx1, by1), 30);
  }
  Panel none;
  none.series.push_back({"", {0.0, 1.0}, {0.0, 1.0}, kRed, 2.0, Style::Line});
  EXPECT_EQ(render(one(none)).frames[0].legend, (std::array<int, 4>{}));
}

TEST(Chart, PanelsSideBySide) {
  Figure fig;
  fig.width = 1200, fig.height = 500;
  Panel a, b;
  a.series.push_back({"", {0.0, 1.0}, {0.0, 1.0}, kRed, 3.0, Style::Line});
  b.series.push_back({"", {0.0, 1.0}, {1.0, 0.0}, kBlue, 3.0, Style::Line});
  fig.panels = {a, b};
  const auto r = render(fig);
  ASSERT_EQ(r.frames.size(), 2u);
  EXPECT_LT(r.frames[0].right, 600);
  EXPECT_GE(r.frames[1].left, 600);
  EXPECT_EQ(r.frames[0].top, r.frames[1].top);
  EXPECT_EQ(r.frames[1].right - r.frames[1].left, r.frames[0].right - r.frames[0].left);
  EXPECT_GT(count(r.image, kRed, 0, 0, 600, 500), 500);
  EXPECT_EQ(count(r.image, kRed, 600, 0, 1200, 500), 0);
  EXPECT_GT(count(r.image, kBlue, 600, 0, 1200, 500), 500);
  EXPECT_EQ(count(r.image, kBlue, 0, 0, 600, 500), 0);
}

TEST(Chart, AutomaticRangesOfDegenerateData) {
  Panel single;
  single.series.push_back({"", {3}, {2}, kRed, 3.0, Style::Disc});
  const PlotFrame f = render(one(single)).frames[0];
  EXPECT_NEAR(f.y0, 1.9, 1e-12);  // +- 5 % of the value
  EXPECT_NEAR(f.y1, 2.1, 1e-12);
  EXPECT_NEAR(f.x0, 2.85, 1e-12);
  Panel zero;
  zero.series.push_back({"", {0, 1}, {0, 0}, kRed, 3.0, Style::Line});
  const PlotFrame g = render(one(zero)).frames[0];
  EXPECT_DOUBLE_EQ(g.y0, -0.5);
  EXPECT_DOUBLE_EQ(g.y1, 0.5);
  const PlotFrame e = render(one(Panel{})).frames[0];
  EXPECT_DOUBLE_EQ(e.x0, 0.0);
  EXPECT_DOUBLE_EQ(e.x1, 1.0);
}

TEST(Chart, LongSeriesKeepTheirEnvelope) {
  // 200k points alternating between -1 and 1: decimated to the per-column extremes, the drawn
  // band still reaches both.
  Panel p;
  p.y_range = Range{-1.2, 1.2};
  Series s{"", {}, {}, kRed, 2.0, Style::Line};
  for (int i = 0; i < 200000; ++i) s.x.push_back(i * 1e-5), s.y.push_back(i % 2 ? 1.0 : -1.0);
  p.series.push_back(s);
  const auto r = render(one(p));
  const PlotFrame& f = r.frames[0];
  for (double y : {-0.98, 0.0, 0.98}) EXPECT_EQ(r.image.at(f.to_px_x(1.0), f.to_px_y(y)), kRed) << y;
  EXPECT_NE(r.image.at(f.to_px_x(1.0), f.to_px_y(1.1)), kRed);
}

TEST(Chart, MissingFont) {
  Panel p{"Title", "x", "y", {}};
  p.series.push_back({"named", {0.0, 1.0}, {0.0, 1.0}, kRed, 2.0, Style::Line});
  Figure fig = one(p);
  fig.font = "/nonexistent/font.ttf";
  EXPECT_THROW(render(fig), std::runtime_error);
  fig.require_font = false;
  const auto r = render(fig);
  EXPECT_FALSE(r.text);
  const PlotFrame& f = r.frames[0];
  EXPECT_EQ(dark(r.image, 0, 0, r.image.width, f.top - 1), 0);  // no title
  EXPECT_EQ(f.legend, (std::array<int, 4>{}));                 // no legend without names
  EXPECT_GT(count(r.image, kRed), 300);                         // the data is there
}

// A size or range the caller asked for is an input error (exit 2 in the app); a figure without
// panels is a programming error (std::invalid_argument, exit 4).
TEST(Chart, BadInputThrows) {
  Figure fig = one(Panel{}, 10, 500);
  EXPECT_THROW(render(fig), vca::common::InputError);
  Figure empty;
  EXPECT_THROW(render(empty), std::invalid_argument);
  Panel p;
  p.x_range = Range{1, 1};
  EXPECT_THROW(render(one(p)), vca::common::InputError);
  Figure two_narrow = one(Panel{}, 64, 64);
  two_narrow.panels.resize(4);  // 16 px per panel: no room for the labels
  EXPECT_THROW(render(two_narrow), vca::common::InputError);
}
