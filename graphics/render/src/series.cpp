// Common scales of a series of flux-density images (series.hpp): the same ranges a single image
// computes (draw_flux_density), taken over every frame.
#include <vca/render/series.hpp>

#include <algorithm>
#include <numbers>
#include <stdexcept>
#include <utility>

#include "plot_common.hpp"

namespace vca::render {

SeriesScale::SeriesScale(const mesh::TriMesh& mesh, PlotOptions base)
    : mesh_(&mesh),
      base_(std::move(base)),
      B_max_(mesh.num_triangles(), 0.0),
      psi_min_(mesh.num_triangles(), 1e300),
      psi_max_(mesh.num_triangles(), -1e300) {}

void SeriesScale::add(std::span<const double> psi, ElementField B_mag) { add_ranges(psi, B_mag.values, {}); }

void SeriesScale::add(std::span<const double> psi, std::span<const double> B_mag) { add_ranges(psi, {}, B_mag); }

void SeriesScale::add_ranges(std::span<const double> psi, std::span<const double> element,
                             std::span<const double> nodal) {
  const mesh::TriMesh& m = *mesh_;
  detail::check_field(m, psi, "psi");
  const detail::BSource B = detail::BSource::make(m, nodal, element);
  const int n = m.order == 2 ? 6 : 3;
  for (std::size_t t = 0; t < m.num_triangles(); ++t)
    for (int k = 0; k < n; ++k) {
      const int id = k < 3 ? m.tri[t][k] : m.tri_mid[t][k - 3];
      B_max_[t] = std::max(B_max_[t], B.node_value(m, t, k));
      psi_min_[t] = std::min(psi_min_[t], psi[static_cast<std::size_t>(id)]);
      psi_max_[t] = std::max(psi_max_[t], psi[static_cast<std::size_t>(id)]);
    }
  ++frames_;
}

PlotOptions SeriesScale::options(Renderer& renderer) const {
  if (frames_ == 0) throw std::logic_error("render: SeriesScale::options() before any frame was added");
  const mesh::TriMesh& m = *mesh_;
  PlotOptions o = base_;
  if (!o.window) {
    // As a single image: colour-bar labels estimated from the largest |B| anywhere.
    const double B_all = *std::max_element(B_max_.begin(), B_max_.end());
    PlotOptions est = o;
    if (!est.B_max) est.B_max = B_all > 0 ? B_all : 1.0;
    o.window = renderer.view_window(m, est);
  }
  const std::vector<char> vis = detail::visible_triangles(m, *o.window, o.mirror);
  double B_hi = 0, psi_lo = 1e300, psi_hi = -1e300;
  for (std::size_t t = 0; t < m.num_triangles(); ++t) {
    if (!vis[t]) continue;
    B_hi = std::max(B_hi, B_max_[t]);
    psi_lo = std::min(psi_lo, psi_min_[t]);
    psi_hi = std::max(psi_hi, psi_max_[t]);
  }
  if (!o.B_max) o.B_max = B_hi > 0 ? B_hi : 1.0;
  if (!o.flux_per_line && psi_hi > psi_lo) o.flux_per_line = 2 * std::numbers::pi * detail::flux_spacing(psi_lo, psi_hi, o);
  return o;
}

}  // namespace vca::render
