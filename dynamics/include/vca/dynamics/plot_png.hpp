#pragma once
// A small self-contained line-plot rasteriser: axes with "nice" ticks, tick labels, axis labels,
// title and legend, anti-aliased lines, written as PNG (stb_image_write) with text rendered by
// stb_truetype from DejaVu Sans. No state outside the objects; safe to use from several threads
// on different plots. (Meant to be hoisted to a shared place; it depends on nothing of vca.)
#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace vca::plot {

using Rgb = std::array<unsigned char, 3>;

struct Series {
  std::string name;        ///< legend entry ("" = no legend entry)
  std::vector<double> x, y;
  Rgb color{31, 119, 180};
  double width_px = 2.0;   ///< line width
  bool dashed = false;
};

struct LinePlot {
  std::string title, xlabel, ylabel;
  std::vector<Series> series;
  int width = 1000, height = 600;  ///< pixels
  /// Font file; the default is Debian's fonts-dejavu-core.
  std::string font = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
};

/// Round-number axis ticks covering [lo, hi] with about @p target intervals (1, 2, 5 x 10^k).
std::vector<double> nice_ticks(double lo, double hi, int target = 6);

/// An RGB raster of the plot (row-major, top row first, 3 bytes per pixel).
struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
  Rgb at(int x, int y) const {
    const std::size_t i = 3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x));
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
};

/// Plot area in pixels (left, top, right, bottom), and the data ranges chosen, for tests.
struct PlotFrame {
  int left, top, right, bottom;
  double x0, x1, y0, y1;
  int to_px_x(double x) const;
  int to_px_y(double y) const;
};

/// Draw @p plot; throws std::runtime_error if the font cannot be read.
Image render(const LinePlot& plot, PlotFrame* frame = nullptr);
/// Encode as PNG into memory.
std::vector<unsigned char> encode_png(const Image& img);
/// render + encode + write.
void write_png(const LinePlot& plot, const std::filesystem::path& file);

}  // namespace vca::plot
