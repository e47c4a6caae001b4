#pragma once
// The renderer's images are vca::raster's RGBA8 Image (OSMesa's RGBA buffer is copied into it
// directly) and its PNG functions (libpng); these names keep vca::render's vocabulary.
#include <vca/raster/image.hpp>
#include <vca/raster/png.hpp>

namespace vca::render {

using raster::Image;
using raster::PixelAllocator;
using raster::read_png;
using raster::Rgb8;
using raster::write_png;

}  // namespace vca::render
