#pragma once
// Off-screen images of the field (issue 5): the flux-density map and the iron saturation map of
// one solution, rendered with OSMesa (software OpenGL: no GPU, no display) and labelled with
// real text (stb_truetype + DejaVu Sans). Method: docs/theory.md section 4.
//
// Input is the mesh and two nodal fields, one value per mesh node (vertices and mid-nodes):
//   psi   = r A_phi [Wb/rad]: flux lines are its contours; the flux between two neighbouring
//           lines is 2 pi dpsi [Wb] (T4.2)
//   B_mag = |B| [T], a smooth (recovered) nodal field, or an ElementField: values per element
//           node, so that |B| may jump across region interfaces (iron/air: B_t jumps by mu_r).
#include <array>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <vca/mesh/geometry.hpp>
#include <vca/mesh/material_spec.hpp>
#include <vca/mesh/tri_mesh.hpp>
#include <vca/render/image.hpp>

namespace vca::render {

/// |B| [T] per element node, discontinuous across elements: value k of triangle t at index
/// t * n + k, n = 3 (order 1) or 6 (order 2, local order v0 v1 v2 m01 m12 m20 of
/// TriMesh::tri6). Interpolated with the element's shape functions (T4.1). Use it for a field
/// recovered per region: a nodal field blurs the jump of |B| at iron surfaces over one element.
struct ElementField {
  std::span<const double> values;
};

/// What the saturation map needs to know about one mesh region.
struct RegionSaturation {
  bool is_iron = false;  ///< coloured by |B| / knee if true, drawn grey otherwise
  double knee = 1.5;     ///< saturation knee B_knee [T] (MaterialSpec::B_knee)
};

/// One RegionSaturation per mesh region, from the materials of the problem: is_iron() and
/// B_knee of the region's material; regions whose material is not in @p materials are not iron.
std::vector<RegionSaturation> saturation_regions(
    const mesh::TriMesh& mesh, const std::map<std::string, mesh::MaterialSpec>& materials);

/// Options shared by both maps. SI inside: the CLI converts its mm options.
struct PlotOptions {
  int width = 1920, height = 1080;  ///< image size [px], each 64..8192
  /// View window [m]. Unset: the bounding box of the regions of kind Normal plus 8 % margin,
  /// widened towards the plot's aspect ratio by at most 1.6 x and within the mesh. With
  /// mirror, r0 may be < 0.
  std::optional<mesh::Box> window;
  bool mirror = false;  ///< also draw the mirror image r -> -r (the full r-z plane, paper Fig. 6)
  std::string title;    ///< first title line, e.g. plot_title(case, x, I)
  /// Flux lines: about this many over the psi range in view; the spacing is rounded to a
  /// 1-2-5 multiple of a power of ten in Wb of flux per line.
  int flux_lines = 24;
  /// Flux between neighbouring lines, 2 pi dpsi [Wb]; overrides flux_lines (fixed spacing for
  /// the frames of a stroke animation).
  std::optional<double> flux_per_line;
  /// Top of the |B| colour bar [T]; unset = max |B| over the nodes in view (fix it for frames).
  std::optional<double> B_max;
  /// Sub-triangle level for order-2 meshes (a power of two 1..16); 0 = automatic (sub-triangle
  /// edges <= 6 px, at least 2 per element edge). Order-1 meshes are drawn at level 1 (exact).
  int subdivision = 0;
  bool flux_lines_on_saturation = false;  ///< draw thin flux lines on the saturation map too
  /// Extra closed outlines [m], drawn on both maps like the region outlines: parts that are not
  /// mesh regions, e.g. the coil window moving through the band region of a sweep's fixed mesh.
  std::vector<mesh::Polygon> outlines;
  /// Regions (by name) whose edges are not outlined: a region that is no physical boundary,
  /// e.g. the coil's travel band of a sweep's mesh (air-like copper everywhere but in the coil
  /// window). std::invalid_argument for a name the mesh does not have.
  std::vector<std::string> hidden_outlines;
};

/// Where things landed in the image. Pixel coordinates: x right, y down, pixel (i, j) covers
/// [i, i+1) x [j, j+1).
struct PlotFrame {
  mesh::Box window;               ///< data window shown [m] (r0 < 0 only when mirrored)
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;  ///< plot rectangle [px]
  double px_per_m = 0;            ///< scale, equal in r and z
  double cbar_x0 = 0, cbar_y0 = 0, cbar_x1 = 0, cbar_y1 = 0;  ///< colour-bar rectangle [px]
  double cbar_lo = 0, cbar_hi = 1;  ///< values at the bottom and top of the colour bar
  std::vector<double> cbar_ticks;   ///< labelled values on the colour bar
  std::vector<double> r_ticks, z_ticks;  ///< labelled axis positions [m]

  double x_of(double r) const { return x0 + (r - window.r0) * px_per_m; }
  double y_of(double z) const { return y0 + (window.z1 - z) * px_per_m; }
  double r_of(double x) const { return window.r0 + (x - x0) / px_per_m; }
  double z_of(double y) const { return window.z1 - (y - y0) / px_per_m; }
  /// Row (continuous y) of colour-bar value v.
  double cbar_y_of(double v) const {
    return cbar_y1 - (v - cbar_lo) / (cbar_hi - cbar_lo) * (cbar_y1 - cbar_y0);
  }
};

struct FluxDensityImage {
  Image image;
  PlotFrame frame;                  ///< colour bar in [T]
  std::vector<double> psi_levels;   ///< psi of the drawn flux lines [Wb/rad], k * dpsi
  double dpsi = 0;                  ///< [Wb/rad]; flux between lines 2 pi dpsi [Wb]
  double B_max_in_view = 0;         ///< max nodal |B| over triangles in view [T]
  int subdivision = 1;              ///< largest sub-triangle level used
  std::size_t sub_triangles = 0;    ///< number of sub-triangles drawn (one half-plane)
};

struct SaturationImage {
  Image image;
  PlotFrame frame;            ///< colour bar in |B| / B_knee (above 1 = saturated)
  bool any_iron = false;      ///< some region is iron
  double max_B = 0;           ///< |B| at the node of max |B| / knee over iron elements' nodes [T]
  double max_ratio = 0;       ///< that max of |B| / B_knee [-]
  mesh::Point max_at{0, 0};   ///< where [m]
  int max_region = -1;        ///< region index of that node's iron triangle
  bool max_in_view = false;   ///< marker drawn (the max lies inside the window)
  bool saturated = false;     ///< max_ratio > 1
  double marker_radius = 0;   ///< ring of the marker around max_at [px]
  std::array<double, 4> label_box{};  ///< x0, y0, x1, y1 of the max label [px] (if max_in_view)
};

/// Title line "CASE: x = 12.0 mm, I = 1.80 A" (position [m], current per turn [A]).
std::string plot_title(const std::string& case_name, double x, double current);

/// Renders images; owns one OSMesa context, its frame buffer and the fonts, reused across calls
/// (creating the context and compiling its shaders on first use costs tens of ms, the first
/// touch of its buffers more: keep one Renderer for all frames of a sweep). Not thread-safe:
/// use one Renderer per thread (tested). Throws std::runtime_error if OSMesa or the font are unavailable,
/// vca::InputError for options a user chose that cannot be drawn (image size outside 64..8192 px or
/// too small for the labels, empty window, B_max or flux_per_line not positive, flux_lines < 1,
/// more than 2000 flux lines in view, a bad subdivision level: exit 2 in the app) and
/// std::invalid_argument on input the program made inconsistent (field sizes, non-finite values,
/// mesh structure, outlines, hidden_outlines, saturation entries).
class Renderer {
 public:
  Renderer();
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// |B| shaded with viridis, flux lines (contours of psi), region outlines, axes in mm, colour
  /// bar in T, title. Output file names for the app: flux_density.png, and with
  /// options.mirror = true flux_density_mirror.png.
  FluxDensityImage flux_density(const mesh::TriMesh& mesh, std::span<const double> psi,
                                std::span<const double> B_mag, const PlotOptions& options);
  FluxDensityImage flux_density(const mesh::TriMesh& mesh, std::span<const double> psi, ElementField B_mag,
                                const PlotOptions& options);

  /// Iron regions coloured by |B| / B_knee (viridis on [0, 1]); above the knee red with black
  /// hatching and the knee contour drawn; other regions light grey; the maximum marked and
  /// labelled. Output file name used by the app: saturation.png.
  SaturationImage saturation(const mesh::TriMesh& mesh, std::span<const double> psi,
                             std::span<const double> B_mag,
                             const std::vector<RegionSaturation>& regions,
                             const PlotOptions& options);
  SaturationImage saturation(const mesh::TriMesh& mesh, std::span<const double> psi, ElementField B_mag,
                             const std::vector<RegionSaturation>& regions, const PlotOptions& options);

  /// The data window flux_density() shows for @p options on @p mesh [m]: options.window if set,
  /// else the automatic one, laid out for a colour bar [0, options.B_max] (1 T if unset; only
  /// the width of its tick labels matters). Throws std::invalid_argument like flux_density().
  mesh::Box view_window(const mesh::TriMesh& mesh, const PlotOptions& options);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// One-shot helpers (a temporary Renderer each).
FluxDensityImage render_flux_density(const mesh::TriMesh& mesh, std::span<const double> psi,
                                     std::span<const double> B_mag, const PlotOptions& options);
SaturationImage render_saturation(const mesh::TriMesh& mesh, std::span<const double> psi,
                                  std::span<const double> B_mag,
                                  const std::vector<RegionSaturation>& regions,
                                  const PlotOptions& options);

}  // namespace vca::render
