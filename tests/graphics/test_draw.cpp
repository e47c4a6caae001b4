// Coverage of strokes and marks at known pixels: a horizontal stroke covers exactly the rows
// within its half-width (box-filter estimate clamp(h + 1/2 - d, 0, 1)), a disc's coverage sums
// to its area, a box's to its exact area; max() combination blends overlaps once; clipping;
// fill_rect opacity.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <vca/raster/draw.hpp>

using namespace vca::raster;

namespace {
double total(const Coverage& c, int w, int h) {
  double s = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) s += c.at(x, y);
  return s;
}
constexpr Rgb8 kBlack{0, 0, 0};
}  // namespace

TEST(Draw, HorizontalStrokeCoversItsRows) {
  Image img(60, 40);
  Coverage cov(60, 40);
  cov.segment(10, 20.5, 50, 20.5, 3.0);  // rows 19, 20, 21 have centres at distance <= 1
  cov.composite(img, kBlack);
  for (int x = 12; x <= 47; ++x) {
    EXPECT_EQ(img.at(x, 18), (Rgb8{255, 255, 255})) << x;
    for (int y = 19; y <= 21; ++y) EXPECT_EQ(img.at(x, y), kBlack) << x << "," << y;
    EXPECT_EQ(img.at(x, 22), (Rgb8{255, 255, 255})) << x;
  }
  // Width 2: the rows next to the centre row are half covered: 255 - 128 * 255 / 255 = 127.
  Image half(60, 40);
  cov.segment(10, 20.5, 50, 20.5, 2.0);
  cov.composite(half, kBlack);
  EXPECT_EQ(half.at(30, 20), kBlack);
  EXPECT_EQ(half.at(30, 19).r, 127);
  EXPECT_EQ(half.at(30, 21).r, 127);
  EXPECT_EQ(half.at(30, 22).r, 255);
  // Round caps: coverage along the axis ends half a width (+ half a pixel) past the end points.
  EXPECT_EQ(half.at(50, 20), kBlack);
  EXPECT_EQ(half.at(51, 20).r, 255);
  EXPECT_EQ(half.at(9, 20), kBlack);
  EXPECT_EQ(half.at(8, 20).r, 255);
}

TEST(Draw, CoverageIntegratesToTheArea) {
  const int w = 80, h = 80;
  for (double r : {3.0, 5.5, 12.25}) {
    Coverage cov(w, h);
    cov.disc(40.3, 39.6, r);
    // The ramp's continuum integral is pi r^2 + pi / 12; pixel sampling adds a little.
    EXPECT_NEAR(total(cov, w, h), std::numbers::pi * r * r, 0.01 * std::numbers::pi * r * r + 0.5) << r;
  }
  Coverage box(w, h);
  box.box(10.25, 10.0, 20.75, 15.0);  // 10.5 x 5 px: columns 10 and 20 three quarters covered
  EXPECT_NEAR(total(box, w, h), 52.5, 1e-5);
  EXPECT_NEAR(box.at(10, 12), 0.75f, 1e-6);
  EXPECT_NEAR(box.at(15, 12), 1.0f, 1e-6);
  EXPECT_NEAR(box.at(20, 14), 0.75f, 1e-6);
  EXPECT_EQ(box.at(21, 12), 0.0f);
  // A long stroke: length x width plus the two round caps (pi h^2).
  Coverage line(w, h);
  line.segment(10.0, 40.0, 70.0, 40.0, 4.0);
  EXPECT_NEAR(total(line, w, h), 60.0 * 4.0 + std::numbers::pi * 4.0, 0.01 * 250.0);
}

TEST(Draw, OverlapsCombineByMaximum) {
  Image img(40, 40);
  Coverage cov(40, 40);
  cov.segment(10, 10, 30, 30, 3.0);  // a cross: the centre is covered by both arms
  cov.segment(10, 30, 30, 10, 3.0);
  cov.composite(img, kBlack, 0.5);
  EXPECT_EQ(img.at(20, 20).r, 127);  // once at 50 %, not 75 %
  EXPECT_EQ(img.at(12, 12).r, 127);
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 40; ++x) ASSERT_EQ(cov.at(x, y), 0.0f);  // composite cleared the mask
  const Image before = img;
  cov.composite(img, kBlack);
  EXPECT_TRUE(img.rgba == before.rgba);
}

TEST(Draw, ClipLimitsTheShapes) {
  Image img(50, 50);
  Coverage cov(50, 50);
  cov.set_clip({10, 10, 30, 30});
  cov.disc(10, 10, 8);
  cov.segment(0, 40, 50, 0, 2);
  cov.composite(img, kBlack);
  int dark = 0;
  for (int y = 0; y < 50; ++y)
    for (int x = 0; x < 50; ++x) {
      const bool in = x >= 10 && x < 30 && y >= 10 && y < 30;
      if (!in) {
        ASSERT_EQ(img.at(x, y), (Rgb8{255, 255, 255})) << x << "," << y;
      }
      dark += img.at(x, y).r < 128;
    }
  EXPECT_GT(dark, 40);
  EXPECT_EQ(img.at(11, 11), kBlack);
}

TEST(Draw, FillRectBlends) {
  Image img(10, 10, {0, 0, 255});
  fill_rect(img, 2, 3, 5, 6, {255, 0, 0}, 1.0);
  fill_rect(img, 6, 6, 20, 20, {255, 255, 255}, 0.5);  // clipped to the image
  EXPECT_EQ(img.at(2, 3), (Rgb8{255, 0, 0}));
  EXPECT_EQ(img.at(4, 5), (Rgb8{255, 0, 0}));
  EXPECT_EQ(img.at(5, 5), (Rgb8{0, 0, 255}));
  EXPECT_EQ(img.at(9, 9), (Rgb8{128, 128, 255}));  // (0 * 127 + 255 * 128 + 127) / 255 = 128
  EXPECT_EQ(img.at(5, 6), (Rgb8{0, 0, 255}));
}
