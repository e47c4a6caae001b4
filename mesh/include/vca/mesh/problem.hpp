#pragma once
// A complete axisymmetric magnetostatic problem at one configuration (one coil position).
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <vca/mesh/geometry.hpp>
#include <vca/mesh/material_spec.hpp>

namespace vca::mesh {

/// A coil: uniform current density over its cross-section, along +phi for positive current.
struct Coil {
  std::string name;
  int region = -1;           ///< index into Problem::regions (the coil's own region, or a band)
  double turns = 1;          ///< N [-]
  double current = 0;        ///< I per turn [A], signed (+ = along +phi)
  /// If set, the coil's true cross-section is this box inside `region` (a band of air that the
  /// coil travels in, meshed once for a whole sweep); elements are clipped against it.
  std::optional<Box> window;
  bool moves = false;        ///< generic cases: the window moves with the position x
  double area = 0;           ///< cross-section [m^2] (window, or region); set by finalise()
  /// Gross current density J = N I / A [A/m^2].
  double current_density() const { return turns * current / area; }
};

/// A permanent magnet region, magnetised along (cos a, sin a) in the (r, z) plane.
struct Magnet {
  int region = -1;
  double direction = 1.5707963267948966;  ///< angle from +r towards +z [rad]; +z = pi/2
};

enum class BoundaryKind {
  Dirichlet,     ///< A = 0 on the far boundary
  Open,          ///< shell transformation to infinity between r_in and r_out
  UniformField,  ///< A = B0 r / 2 on the far boundary (uniform axial field B0)
};
enum class DomainShape { Semicircle, Rectangle };

struct BoundarySpec {
  /// A default-constructed spec is A = 0, the one kind that every mesh supports (hand-made
  /// structured meshes have no shell). The case format's default is Open (casefile
  /// read_boundary, docs/case-format.md): on the paper case an A = 0 semicircle of 3x the model's
  /// half-diagonal leaves psi and L 0.2 % low at the stroke's end, the open shell at 1.5x is
  /// within 3.4e-5 of A = 0 at 12x at 4 % more unknowns (docs/validation.md, "Outer boundary").
  BoundaryKind kind = BoundaryKind::Dirichlet;
  DomainShape shape = DomainShape::Semicircle;
  /// Semicircle: radius of the far boundary (Dirichlet/UniformField) or the inner radius of the
  /// shell (Open), centred on the axis at the middle of the model's z extent [m]. 0 = automatic.
  double radius = 0;
  /// Rectangle: the domain box; r0 must be 0 [m]. Unset = automatic.
  std::optional<Box> box;
  /// Semicircle: centre on the axis [m]; unset = the middle of the model's z extent.
  std::optional<double> center_z;
  /// Automatic size = factor x the model's half-diagonal; 0 = the default of the kind:
  /// padding_factor_default(kind).
  double padding_factor = 0;
  double shell_ratio = 1.5;     ///< Open: r_out / r_in
  double B0 = 0;                ///< UniformField: axial flux density [T]
};

/// Default padding factor of an automatic domain: 1.5 for the open boundary (the shell maps the
/// exterior exactly, so it only has to enclose the model: 1.2 / 1.5 / 3 agree within 1e-5 on the
/// paper case), 3 for A = 0 or A = B0 r / 2 on the far boundary (its truncation error falls with
/// the distance: 0.2 % on psi and L at 3, 0.03 % at 6, docs/validation.md "Outer boundary").
inline double padding_factor_default(BoundaryKind kind) { return kind == BoundaryKind::Open ? 1.5 : 3.0; }

struct MeshControls {
  double size = 0;            ///< global target size in regions [m]; 0 = automatic
  double min_angle_deg = 20.7;  ///< CGAL bound B = sqrt(2), sin(a) = 1/(2B) -> 20.7 deg
  double grading = 0.25;      ///< size growth per unit distance away from regions [-] (h += g d)
  double max_size = 0;        ///< cap in the background air [m]; 0 = automatic
  double max_segment_deg = 5; ///< arc discretisation [deg]
  int order = 2;              ///< element order 1 or 2
  /// Refuse to mesh above this estimated triangle count (mesh_bounds.hpp): 2e6 P2 triangles take
  /// about 5 GB and a few minutes to solve on 2 cores; the bundled cases need 2.5e3-6e3.
  double max_elements = 2e6;
  std::map<std::string, double> region_size;  ///< per-region size [m]
  struct Refine {
    Box box;
    double size = 0;  ///< [m]
  };
  std::vector<Refine> refine;  ///< local size inside boxes [m]
};

/// Largest gross current density accepted [A/m^2] = 1e5 A/mm^2: a thousand times a continuously
/// rated copper winding and far beyond a short pulse; a value above it is a typo, and near 1e300
/// it overflows the load to inf (issue 13).
inline constexpr double max_current_density = 1e11;
/// Most turns accepted [-]: 1e9 turns of the thinnest wire fill square metres; above it the flux
/// linkage N * Phi and the inductances overflow.
inline constexpr double max_turns = 1e9;

/// The one check of a coil's current: finite, and |N I / A| <= max_current_density. Throws
/// InputError naming @p file and @p key, the current density in A/mm^2 and the bound.
void check_coil_current(const Coil& coil, double I, const std::string& file, const std::string& key);

struct Problem {
  std::string name;
  std::vector<Region> regions;
  std::map<std::string, MaterialSpec> materials;
  std::vector<Coil> coils;
  std::vector<Magnet> magnets;
  BoundarySpec boundary;
  MeshControls mesh;
  std::string background_material = "air";

  int region_index(const std::string& name) const;  ///< -1 if absent
  /// Bounding box of all regions [m].
  Box model_box() const;
  /// Link coils to their polygons and check the description; throws InputError naming @p file.
  void finalise(const std::string& file);
};

/// Simple polygons, disjoint interiors (shared edges allowed). Throws InputError naming @p file.
void check_region_geometry(const Problem& problem, const std::string& file);

}  // namespace vca::mesh
