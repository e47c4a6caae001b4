#pragma once
// Bounded cost before meshing (issue 13): the geometry and the size field are checked for sane
// proportions, and the number of triangles (and the memory of mesh + solve) is estimated from
// them, so that no accepted input can crash CGAL, run for hours or exhaust memory.
#include <string>

#include <vca/mesh/problem.hpp>

namespace vca::mesh {

/// Smallest length allowed relative to the domain extent D (the far boundary's radius, or the
/// domain box's larger side): the model's extent, every mesh size and the shell width must be at
/// least 1e-6 D. Doubles carry 16 digits; CGAL's predicates on points 1e-15 D apart fail (SIGFPE),
/// and 1e-6 leaves ten digits of headroom. A 30 mm actuator may sit in a 30 km domain.
inline constexpr double min_relative_length = 1e-6;

/// Most boundary vertices (region polygons with their arcs, the far boundary, the shell's inner
/// arc) the mesher accepts: splitting constraints and CGAL's insertion stay below a second.
inline constexpr double max_boundary_vertices = 200000;

/// Estimated peak memory per triangle of mesh + P2 solve [bytes], measured on
/// cases/paper_cvca.toml (docs/performance.md, "Mesh cost estimate").
inline constexpr double bytes_per_triangle = 2500;

/// The far boundary as the mesher builds it.
struct Domain {
  DomainShape shape = DomainShape::Semicircle;
  double zc = 0;       ///< semicircle centre on the axis [m]
  double R_in = 0;     ///< open boundary: inner radius of the shell [m] (= R_out otherwise)
  double R_out = 0;    ///< outer radius [m]
  Box box;             ///< rectangle domain [m]
  double extent() const;  ///< D: R_out, or the box's larger side [m]
};
/// The domain of a problem whose boundary is complete (complete_domain()).
Domain domain_of(const Problem& pb);

struct MeshEstimate {
  double triangles = 0;          ///< expected number of triangles [-]
  double boundary_vertices = 0;  ///< vertices of the constraint graph [-]
  double bytes = 0;              ///< expected peak memory of mesh + solve [bytes]
  bool exceeded = false;         ///< the estimate stopped early above the limit
};

/// Expected triangle count N = c * sum over the domain of dA / (sqrt(3)/4 h_eff(p)^2):
/// equilateral triangles of side h_eff tile the area; c (calibrated on the bundled cases,
/// docs/performance.md) accounts for CGAL's triangles being smaller than the bound. h_eff(p) =
/// min(h(p), t) where t is the thickness 2A/P of the region (or the open boundary's shell) holding
/// p: a thin region forces elements no larger than its thickness whatever the size field says.
/// The integral is taken on a quadtree refined until cells are smaller than 2 h_eff (cells are
/// refined using a lower bound of h_eff over the cell, so no thin feature is skipped); it stops
/// early once the count passes @p limit (then `exceeded`). Adds 2 triangles per boundary vertex.
MeshEstimate estimate_mesh(const Problem& pb, double limit);

/// Every check before meshing: finite lengths, the proportions above (each violation names its
/// key, the value in mm and the bound), then the estimate against pb.mesh.max_elements. Throws
/// InputError naming @p file. Needs a complete domain (complete_domain()).
void check_mesh_bounds(const Problem& pb, const std::string& file);

}  // namespace vca::mesh
