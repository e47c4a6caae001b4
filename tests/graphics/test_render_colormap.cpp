// The viridis table and its lookup (colormap.hpp).
#include <gtest/gtest.h>

#include <cmath>

#include <vca/render/colormap.hpp>

namespace {

TEST(RenderColormap, ViridisTableIsTheMatplotlibOne) {
  const auto& t = vca::render::viridis_table();
  ASSERT_EQ(t.size(), 256u);
  // First, middle and last entries of matplotlib's _viridis_data.
  EXPECT_FLOAT_EQ(t[0][0], 0.267004f);
  EXPECT_FLOAT_EQ(t[0][1], 0.004874f);
  EXPECT_FLOAT_EQ(t[0][2], 0.329415f);
  EXPECT_FLOAT_EQ(t[127][0], 0.128729f);
  EXPECT_FLOAT_EQ(t[127][1], 0.563265f);
  EXPECT_FLOAT_EQ(t[127][2], 0.551229f);
  EXPECT_FLOAT_EQ(t[255][0], 0.993248f);
  EXPECT_FLOAT_EQ(t[255][1], 0.906157f);
  EXPECT_FLOAT_EQ(t[255][2], 0.143936f);
}

// Viridis is designed with monotonically increasing lightness; a transcription error in the
// table would break it. Relative luminance of the sRGB-linearised entries (ITU-R BT.709).
TEST(RenderColormap, LuminanceIncreasesMonotonically) {
  auto lin = [](float c) { return c <= 0.04045f ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); };
  const auto& t = vca::render::viridis_table();
  double prev = -1;
  for (const auto& c : t) {
    const double y = 0.2126 * lin(c[0]) + 0.7152 * lin(c[1]) + 0.0722 * lin(c[2]);
    EXPECT_GT(y, prev);
    prev = y;
  }
}

TEST(RenderColormap, LookupHitsTheEntriesAndInterpolates) {
  const auto lut = vca::render::viridis_rgb8();
  for (int i = 0; i < 256; ++i) EXPECT_EQ(vca::render::viridis(i / 255.0), lut[i]) << i;
  EXPECT_EQ(vca::render::viridis(-1.0), lut[0]);
  EXPECT_EQ(vca::render::viridis(2.0), lut[255]);
  const auto mid = vca::render::viridis(100.5 / 255.0);
  EXPECT_NEAR(mid.g, 0.5 * (lut[100].g + lut[101].g), 0.5 + 1e-9);
}

}  // namespace
