#pragma once
// The two maps, drawn with a Renderer's resources.
#include <span>
#include <vector>

#include <vca/render/plot.hpp>

#include "plot_common.hpp"

namespace vca::render::detail {

/// The flux-density map's layout, colour-bar labels for [0, est_hi] [T].
Layout flux_density_layout(const Resources& res, const mesh::TriMesh& mesh, const PlotOptions& opt, double est_hi);
FluxDensityImage draw_flux_density(Resources& res, const mesh::TriMesh& mesh, std::span<const double> psi,
                                   const BSource& B, const PlotOptions& opt);
SaturationImage draw_saturation(Resources& res, const mesh::TriMesh& mesh, std::span<const double> psi,
                                const BSource& B, const std::vector<RegionSaturation>& regions,
                                const PlotOptions& opt);

}  // namespace vca::render::detail
