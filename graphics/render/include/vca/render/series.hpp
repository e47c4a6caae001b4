#pragma once
// Common scales for a series of flux-density images of one mesh: the frames of a stroke
// animation (`vca sweep --render`). Frames drawn with the options of one SeriesScale show the
// same window, the same colour bar [0, B_max] and flux lines at the same levels psi_k = k dpsi
// (the same flux 2 pi dpsi between neighbouring lines, T4.2), so that they can be compared.
//
//   vca::render::SeriesScale scale(mesh, base);  // base: size, mirror, flux_lines, and whatever
//   for (each frame) scale.add(psi, B);          //   of window / B_max / flux_per_line is fixed
//   const PlotOptions o = scale.options(renderer);
//   for (each frame) renderer.flux_density(mesh, psi, B, o);  // o.title per frame
//
// What @p base fixes is kept. Otherwise, with "in view" meaning the triangles flux_density()
// draws for the window (bounding box meets it, open-boundary shell left out):
//   window        = the automatic window (Renderer::view_window) for a colour bar [0, B_all],
//                   B_all the largest |B| of any frame anywhere (as a single image estimates it);
//   B_max         = max over frames of the colour-bar top a single image of that frame would get
//                   with that window (its max |B| over the element nodes in view);
//   flux_per_line = the 1-2-5 value a single image would pick (about base.flux_lines lines)
//                   for the psi range over all frames in view.
#include <cstddef>
#include <span>
#include <vector>

#include <vca/mesh/tri_mesh.hpp>
#include <vca/render/plot.hpp>

namespace vca::render {

class SeriesScale {
 public:
  /// @p mesh must outlive this object; every frame is a field on it.
  SeriesScale(const mesh::TriMesh& mesh, PlotOptions base);

  /// Take a frame's psi (per node) and |B| (element-wise or nodal, as Renderer takes them) into
  /// the ranges: per triangle the max |B| and the psi range over its nodes, maximised over
  /// frames (memory: three numbers per triangle, whatever the number of frames). Throws
  /// std::invalid_argument on sizes that do not fit the mesh or non-finite values.
  void add(std::span<const double> psi, ElementField B_mag);
  void add(std::span<const double> psi, std::span<const double> B_mag);

  std::size_t frames() const { return frames_; }

  /// base with window, B_max and flux_per_line set (flux_per_line stays unset if psi is constant
  /// in view: no lines in any frame). Throws std::logic_error before the first add().
  PlotOptions options(Renderer& renderer) const;

 private:
  void add_ranges(std::span<const double> psi, std::span<const double> element, std::span<const double> nodal);

  const mesh::TriMesh* mesh_;
  PlotOptions base_;
  std::vector<double> B_max_, psi_min_, psi_max_;  ///< per triangle, over frames
  std::size_t frames_ = 0;
};

}  // namespace vca::render
