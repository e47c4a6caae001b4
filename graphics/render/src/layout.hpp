#pragma once
// Placement of the plot, axes, colour bar and titles in the image (ticks: vca::raster).
#include <optional>
#include <string>
#include <vector>

#include <vca/mesh/geometry.hpp>
#include <vca/raster/font.hpp>
#include <vca/raster/ticks.hpp>
#include <vca/render/plot.hpp>

namespace vca::render::detail {

using raster::Align;
using raster::Font;
using raster::nearest_125;
using raster::nice_ticks;
using raster::tick_label;
using raster::TickSet;

/// A flux [Wb] with an SI prefix, e.g. "20 µWb".
std::string format_flux(double wb);

struct LayoutSpec {
  int width = 0, height = 0;
  bool mirror = false;
  mesh::Box mesh_box;                ///< bounding box of the mesh (r >= 0) [m]
  mesh::Box focus;                   ///< what the automatic window shows (Normal regions) [m]
  std::optional<mesh::Box> window;   ///< the user's window [m]
  std::vector<std::string> cbar_labels;  ///< colour-bar tick labels (for their width)
  bool cbar_top_box = false;         ///< reserve a box above the colour bar (saturation map)
};

struct Layout {
  PlotFrame frame;
  double s = 0;            ///< base size [px]
  double title_px = 0, subtitle_px = 0, tick_px = 0, label_px = 0;  ///< font pixel heights
  double tick_len = 0;     ///< [px]
  double line_w = 0;       ///< flux-line width [px]
  double title_y = 0, subtitle_y = 0;  ///< baselines [px]
  double cbar_box_y0 = 0, cbar_box_y1 = 0;  ///< the box above the colour bar (cbar_top_box)
  TickSet r_ticks, z_ticks;  ///< in mm
  /// false: a thumbnail too small for legible labels (below about 300 x 200 px): the field and
  /// the colour bar fill the image, no text is drawn (issue 13: size_px = [64, 64]).
  bool text = true;
};

/// Throws std::invalid_argument for sizes outside 64..8192 px or an empty window.
Layout compute_layout(const LayoutSpec& spec, const Font& font);

}  // namespace vca::render::detail
