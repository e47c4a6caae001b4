#pragma once
// Steps both maps share: input checks, the visible part of the mesh and its sub-triangle levels,
// pixel arrays, axes and colour bar (GL pass and text pass).
#include <chrono>
#include <span>
#include <string>
#include <vector>

#include <vca/render/plot.hpp>
#include <vca/render/tessellate.hpp>

#include "canvas.hpp"
#include "layout.hpp"

namespace vca::render::detail {

/// What a Renderer owns across calls.
struct Resources {
  GlContext gl;
  Font regular{raster::kDejaVuSans};
  Font bold{raster::kDejaVuSansBold};
};

inline constexpr Rgb8 kText{25, 25, 25};
inline constexpr Rgba kFrame{40, 40, 40, 255};

/// Debug-level log of the time each phase of a plot took ("render: flux_density tessellate
/// 12.3 ms"), for performance work (vca -v).
class PhaseTimer {
 public:
  explicit PhaseTimer(const char* plot);
  void operator()(const char* phase);

 private:
  const char* plot_;
  std::chrono::steady_clock::time_point t0_;
};

/// Throws std::invalid_argument unless each field has one finite value per node.
void check_field(const mesh::TriMesh& mesh, std::span<const double> f, const char* name);

/// |B| as given: nodal (one value per node, in the tessellation as field 1) or element-wise
/// (one value per element node, evaluated through Tessellation::bary).
struct BSource {
  std::span<const double> nodal, element;
  int npe = 3;  ///< nodes per element
  /// Checks sizes and finiteness (std::invalid_argument).
  static BSource make(const mesh::TriMesh& mesh, std::span<const double> nodal, std::span<const double> element);
  bool is_element() const { return !element.empty(); }
  /// Value at local node k of triangle t.
  double node_value(const mesh::TriMesh& mesh, std::size_t t, int k) const {
    return is_element() ? element[t * static_cast<std::size_t>(npe) + static_cast<std::size_t>(k)]
                        : nodal[static_cast<std::size_t>(k < 3 ? mesh.tri[t][k] : mesh.tri_mid[t][k - 3])];
  }
  /// Value at vertex k of sub-triangle s.
  double at(const mesh::TriMesh& mesh, const Tessellation& tess, std::size_t s, int k) const {
    if (!is_element()) return tess.values[1][static_cast<std::size_t>(tess.tri[s][k])];
    const auto& b = tess.bary[s][k];
    return element_value(element, mesh.order, static_cast<std::size_t>(tess.parent[s]), b[0], b[1]);
  }
  /// Fields for tessellate(): psi, and |B| when nodal.
  std::vector<std::span<const double>> tess_fields(std::span<const double> psi) const {
    if (is_element()) return {psi};
    return {psi, nodal};
  }
};

/// Bounding boxes of the mesh and of its Normal regions (the automatic window's focus) [m].
mesh::Box mesh_box(const mesh::TriMesh& mesh);
mesh::Box focus_box(const mesh::TriMesh& mesh);

/// Image size, mirror, window and the mesh's boxes of @p opt and @p mesh (no colour-bar labels).
LayoutSpec layout_spec(const mesh::TriMesh& mesh, const PlotOptions& opt);

/// Triangles whose bounding box meets the window (or its mirror image when mirrored), except
/// those of the open-boundary shell (its fields are the mapped ones, not physical).
std::vector<char> visible_triangles(const mesh::TriMesh& mesh, const mesh::Box& window, bool mirror);

/// Sub-triangle level per triangle (0 = not visible): 1 for order 1; for order 2 the fixed
/// option, or the power of two that makes sub-triangle edges <= 6 px (2..16).
std::vector<int> subdivision_levels(const mesh::TriMesh& mesh, const std::vector<char>& visible,
                                    double px_per_m, int fixed);

/// Flux-line levels psi_k = k dpsi inside (psi_min, psi_max) (T4.2): dpsi from
/// opt.flux_per_line, else 2 pi dpsi = the 1-2-5 value nearest to 2 pi (psi_max - psi_min) /
/// opt.flux_lines; levels at the extremes are degenerate (psi = 0 on the axis) and left out.
/// Throws std::invalid_argument for bad options or more than 2000 levels.
std::vector<double> flux_levels(double psi_min, double psi_max, const PlotOptions& opt, double& dpsi);
/// The dpsi [Wb/rad] of flux_levels() (0 if psi is constant and flux_per_line unset).
double flux_spacing(double psi_min, double psi_max, const PlotOptions& opt);

/// Region outlines of the visible triangles, except those of opt.hidden_outlines, plus the edges
/// of opt.outlines (closed polygons; a two-point one is a single segment). std::invalid_argument
/// for a polygon of < 2 or non-finite vertices, or a hidden region name the mesh does not have.
std::vector<Segment> outline_segments(const mesh::TriMesh& mesh, const EdgeTable& edges, const std::vector<char>& vis,
                                      const PlotOptions& opt);

/// Segments in pixel coordinates (4 floats each).
std::vector<float> pixel_segments(const std::vector<Segment>& segs, const PlotFrame& f);

/// The axis r = 0 of a mirrored view as a thin dash-dot line.
void draw_symmetry_axis(Canvas& c, const Layout& L);
/// Everything of the axes and the colour bar drawn with GL: frame, ticks, colour ramp outline.
void draw_axes_gl(Canvas& c, const Layout& L);
void draw_colorbar_gl(Canvas& c, const Layout& L, const std::vector<double>& ticks);
/// Their text: tick labels, "r [mm]", "z [mm]", the colour bar's tick labels and its label.
void draw_axes_text(Image& img, const Layout& L, const Font& font);
void draw_colorbar_text(Image& img, const Layout& L, const TickSet& ticks, const std::string& label,
                        const Font& font);
void draw_titles(Image& img, const Layout& L, const std::string& title, const std::string& subtitle,
                 const Resources& res);

}  // namespace vca::render::detail
