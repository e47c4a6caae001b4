#pragma once
// Perceptually uniform colour map: viridis (S. van der Walt, N. Smith, E. Firing, 2015), the
// 256-entry table published with matplotlib (lib/matplotlib/_cm_listed.py, `_viridis_data`),
// released by its authors under CC0 1.0. The table is data; the lookup below is ours.
#include <array>

#include <vca/render/image.hpp>

namespace vca::render {

/// The 256 viridis entries, linear-in-index, sRGB components in [0, 1].
const std::array<std::array<float, 3>, 256>& viridis_table();

/// Colour of @p t in [0, 1] (clamped): piecewise-linear between the 8-bit entries
/// (viridis_rgb8()) placed at t_i = i / 255, rounded. This is what the renderer's 1-D texture
/// does (8-bit texels centred at t_i, linear filtering), so tests predict pixel colours from it.
Rgb8 viridis(double t);

/// 8-bit entries of the table (each component rounded once), as uploaded to the GPU texture.
std::array<Rgb8, 256> viridis_rgb8();

}  // namespace vca::render
