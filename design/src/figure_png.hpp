#pragma once
// The PNG bytes of a chart of the design library (pareto.png, verified_front.png, the refine
// plots): drawn without text, with a warning naming the file, when DejaVu Sans is missing.
#include <vector>

#include <vca/common/log.hpp>
#include <vca/plot/chart.hpp>
#include <vca/raster/png.hpp>

namespace vca::design::detail {

inline std::vector<unsigned char> figure_png(plot::Figure fig, const char* file) {
  fig.require_font = false;
  const plot::RenderedFigure pic = plot::render(fig);
  if (!pic.text) common::log::warn("{}: DejaVu Sans not found (install fonts-dejavu-core); drawn without text", file);
  return raster::encode_png(pic.image);
}

}  // namespace vca::design::detail
