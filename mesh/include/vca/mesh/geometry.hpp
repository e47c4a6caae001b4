#pragma once
// Plain geometric description of an axisymmetric problem in the r-z half plane (r >= 0), SI [m].
#include <string>
#include <vector>

#include <Eigen/Core>

namespace vca::mesh {

using Point = Eigen::Vector2d;  ///< (r, z) [m]

/// Axis-aligned box in the r-z plane [m].
struct Box {
  double r0 = 0, r1 = 0, z0 = 0, z1 = 0;
  double area() const { return (r1 - r0) * (z1 - z0); }
  /// Volume of revolution, 2*pi*int r dA = pi (r1^2 - r0^2) (z1 - z0) [m^3].
  double volume() const;
  bool contains(const Point& p, double tol = 0) const;
};

/// A simple polygon, counter-clockwise, without the closing vertex repeated [m].
/// Arcs are already discretised into straight segments (see discretise_arc()).
struct Polygon {
  std::vector<Point> vertices;
  /// Signed area (positive for CCW) [m^2].
  double signed_area() const;
  /// int r dA (first moment about the axis) [m^3]; volume of revolution = 2*pi*moment_r().
  double moment_r() const;
  Box bounding_box() const;
  /// Point strictly inside (winding number), not on the boundary within @p tol.
  bool contains(const Point& p) const;
  static Polygon rectangle(const Box& b);
};

/// Points of a circular arc from @p a to @p b sweeping @p angle [rad] counter-clockwise if
/// positive (FEMM's convention), split into segments of at most @p max_segment_angle [rad].
/// Returns the interior points only (not a, not b).
std::vector<Point> discretise_arc(const Point& a, const Point& b, double angle,
                                  double max_segment_angle);

/// Role of a region of the mesh.
enum class RegionKind {
  Normal,      ///< a region of the problem description
  Background,  ///< the air that fills the rest of the domain
  Shell,       ///< the open-boundary mapping shell (air) between r_in and r_out
};

struct Region {
  std::string name;
  std::string material;     ///< key into Problem::materials
  Polygon boundary;         ///< CCW [m]
  double mesh_size = 0;     ///< target element size inside [m]; 0 = the global size
  bool has_arcs = false;    ///< true if the boundary contains discretised arcs (areas not exact)
  bool moves = false;       ///< generic cases: translated by the coil position x along z
};

}  // namespace vca::mesh
