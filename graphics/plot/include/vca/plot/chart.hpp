#pragma once
// 2-D charts on the CPU: one or more panels side by side, each with axes, 1-2-5 ticks and grid,
// tick labels, axis labels, title and legend; series drawn as anti-aliased lines (solid or
// dashed) or as markers (dots, discs, squares, crosses). Text is DejaVu Sans through
// vca::raster::Font; PNG through vca::raster::write_png. No state outside the objects: safe to
// use from several threads on different figures.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <vca/raster/font.hpp>
#include <vca/raster/image.hpp>

namespace vca::plot {

using Color = raster::Rgb8;

enum class Style {
  Line,    ///< polyline of width `size`
  Dashed,  ///< polyline, 10 px on / 6 px off along the path
  Dots,    ///< small discs of radius `size` at 80 % opacity (dense point clouds)
  Disc,    ///< opaque discs of radius `size`
  Square,  ///< squares of half side `size`
  Cross,   ///< diagonal crosses of half size `size`
};

struct Series {
  std::string name{};  ///< legend entry ("" = no legend entry)
  std::vector<double> x{}, y{};  ///< points whose x or y is not finite are skipped (lines break there)
  Color color{31, 119, 180};
  double size = 2.0;  ///< line width, or marker radius / half side [px]
  Style style = Style::Line;
};

struct Range {
  double lo = 0, hi = 1;
};

enum class LegendPlace { TopRight, TopLeft, BottomRight, BottomLeft };

struct Panel {
  std::string title{}, xlabel{}, ylabel{};
  std::vector<Series> series{};  ///< drawn in order (later ones on top)
  /// Fixed axis ranges (hi > lo); unset: the data's range widened by the margin at each end.
  std::optional<Range> x_range{}, y_range{};
  double x_margin = 0.05, y_margin = 0.05;  ///< fraction of the data range added at each end
  LegendPlace legend = LegendPlace::TopRight;
};

struct Figure {
  std::vector<Panel> panels;  ///< side by side, equal widths
  int width = 1000, height = 600;  ///< [px]
  std::string font = raster::kDejaVuSans;
  /// true: an unreadable font is an error (std::runtime_error); false: the figure is drawn
  /// without text and RenderedFigure::text is false.
  bool require_font = true;
};

/// Where a panel landed: plot area in pixels (the frame lines are pixel rows top, bottom and
/// columns left, right) and the data ranges shown.
struct PlotFrame {
  int left = 0, top = 0, right = 0, bottom = 0;
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  std::array<int, 4> legend{};  ///< legend box x0, y0, x1, y1 [px] (edges inclusive); zeros: none
  /// Continuous pixel coordinates of a data point: x0 is the centre of column left, x1 of
  /// column right (likewise y1 of row top, y0 of row bottom).
  double x_of(double x) const { return left + 0.5 + (x - x0) / (x1 - x0) * (right - left); }
  double y_of(double y) const { return bottom + 0.5 - (y - y0) / (y1 - y0) * (bottom - top); }
  /// The pixel column / row holding a data point.
  int to_px_x(double x) const;
  int to_px_y(double y) const;
};

struct RenderedFigure {
  raster::Image image;
  std::vector<PlotFrame> frames;  ///< one per panel
  bool text = true;               ///< false if the font could not be read (require_font = false)
};

/// Draw @p figure. Throws vca::InputError (a bad request: exit 2 in the app) for a size outside
/// 64..8192 px, a size too small for the labels or a fixed range without finite lo < hi;
/// std::invalid_argument for a figure without panels (a programming error);
/// std::runtime_error if the font cannot be read and require_font is set.
RenderedFigure render(const Figure& figure);

}  // namespace vca::plot
