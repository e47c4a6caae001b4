#pragma once
// A tiny self-contained raster plotter for the Pareto picture: panels side by side, each with
// axes, "nice" ticks, labels (stb_truetype + DejaVu Sans) and series drawn as dots, markers or
// polylines; written as PNG with stb_image_write (Debian's compiled libstb).
#include <cstdint>
#include <string>
#include <vector>

namespace vca::design::plot {

struct Color {
  std::uint8_t r = 0, g = 0, b = 0;
};

enum class Style { Dots, Line, DashedLine, Disc, Square, Cross };

struct Series {
  std::vector<double> x, y;
  Color color;
  Style style = Style::Dots;
  double size = 2.0;  ///< dot/marker radius or line width [px]
  std::string label;  ///< legend entry ("" = none)
};

struct Panel {
  std::string title, xlabel, ylabel;
  std::vector<Series> series;
  /// Axis ranges; if lo >= hi the range is taken from the data (with 5 % margins).
  double xlo = 0, xhi = 0, ylo = 0, yhi = 0;
};

/// Render the panels side by side into a PNG (bytes). Text needs the DejaVu Sans font at
/// @p font_path; if it cannot be read the picture is drawn without text and @p font_ok is false.
std::vector<unsigned char> render_png(const std::vector<Panel>& panels, int width, int height,
                                      const std::string& font_path, bool* font_ok = nullptr);

/// "Nice" tick positions (steps 1, 2, 5 x 10^k) covering [lo, hi] with about @p target ticks.
std::vector<double> nice_ticks(double lo, double hi, int target = 6);

}  // namespace vca::design::plot
