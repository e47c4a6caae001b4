#include <vca/render/plot.hpp>

#include <stdexcept>

#include <fmt/format.h>

#include <vca/common/error.hpp>
#include <vca/common/units.hpp>

#include "plot_common.hpp"
#include "plots.hpp"

namespace vca::render {

struct Renderer::Impl {
  detail::Resources res;
};

Renderer::Renderer() : impl_(std::make_unique<Impl>()) {}
Renderer::~Renderer() = default;

FluxDensityImage Renderer::flux_density(const mesh::TriMesh& mesh, std::span<const double> psi,
                                        std::span<const double> B_mag, const PlotOptions& options) {
  return detail::draw_flux_density(impl_->res, mesh, psi, detail::BSource::make(mesh, B_mag, {}), options);
}

FluxDensityImage Renderer::flux_density(const mesh::TriMesh& mesh, std::span<const double> psi, ElementField B_mag,
                                        const PlotOptions& options) {
  return detail::draw_flux_density(impl_->res, mesh, psi, detail::BSource::make(mesh, {}, B_mag.values), options);
}

SaturationImage Renderer::saturation(const mesh::TriMesh& mesh, std::span<const double> psi,
                                     std::span<const double> B_mag, const std::vector<RegionSaturation>& regions,
                                     const PlotOptions& options) {
  return detail::draw_saturation(impl_->res, mesh, psi, detail::BSource::make(mesh, B_mag, {}), regions, options);
}

SaturationImage Renderer::saturation(const mesh::TriMesh& mesh, std::span<const double> psi, ElementField B_mag,
                                     const std::vector<RegionSaturation>& regions, const PlotOptions& options) {
  return detail::draw_saturation(impl_->res, mesh, psi, detail::BSource::make(mesh, {}, B_mag.values), regions,
                                 options);
}

mesh::Box Renderer::view_window(const mesh::TriMesh& mesh, const PlotOptions& options) {
  if (options.B_max && !(*options.B_max > 0)) throw common::InputError("", "", 0, "render: B_max must be positive");
  return detail::flux_density_layout(impl_->res, mesh, options, options.B_max.value_or(1.0)).frame.window;
}

FluxDensityImage render_flux_density(const mesh::TriMesh& mesh, std::span<const double> psi,
                                     std::span<const double> B_mag, const PlotOptions& options) {
  Renderer r;
  return r.flux_density(mesh, psi, B_mag, options);
}

SaturationImage render_saturation(const mesh::TriMesh& mesh, std::span<const double> psi,
                                  std::span<const double> B_mag, const std::vector<RegionSaturation>& regions,
                                  const PlotOptions& options) {
  Renderer r;
  return r.saturation(mesh, psi, B_mag, regions, options);
}

std::string plot_title(const std::string& case_name, double x, double current) {
  return fmt::format("{}: x = {:.1f} mm, I = {:.2f} A", case_name, x / common::units::mm, current);
}

std::vector<RegionSaturation> saturation_regions(const mesh::TriMesh& mesh,
                                                 const std::map<std::string, mesh::MaterialSpec>& materials) {
  std::vector<RegionSaturation> out(mesh.regions.size());
  for (std::size_t r = 0; r < mesh.regions.size(); ++r) {
    const auto it = materials.find(mesh.regions[r].material);
    if (it == materials.end()) continue;
    out[r].is_iron = it->second.is_iron();
    out[r].knee = it->second.B_knee;
  }
  return out;
}

}  // namespace vca::render
