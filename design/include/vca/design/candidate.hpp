#pragma once
// From a Pareto design to something that can be built and checked by FEA: the degenerate
// direction fixed (family rule), the stator sized (T5.30), the design selected from the front
// (T5.31), rounded to whole millimetres and checked by the forward circuit (T5.28), and the
// [cvca] geometry (mesh::CvcaParams). docs/theory.md 5.5-5.7.
#include <cstddef>
#include <string>
#include <vector>

#include <vca/design/circuit.hpp>
#include <vca/design/settings.hpp>
#include <vca/mesh/cvca.hpp>

namespace vca::design {

/// Stator thicknesses sized so that the flux stator_safety_factor x Phi stays below B_limit in
/// the iron (T5.30).
struct StatorSizing {
  double Phi = 0;          ///< magnet flux [Wb]; x1, x2 carry k Phi, k = stator_safety_factor
  double x1 = 0;           ///< bottom plate thickness [m]: k Phi / (2 pi r B_lim)
  double x2 = 0;           ///< shell thickness [m]: sqrt((r+g)^2 + k Phi/(pi B_lim)) - (r+g)
  double x3 = 0;           ///< lower yoke height [m]: max(x1, s - l_m)
  double B_core = 0;       ///< axial flux density in the core of radius r: Phi / (pi r^2) [T]
  double R_A = 0, L_A = 0; ///< outer radius and total height [m]
};
StatorSizing size_stator(const DesignSettings& s, const CircuitGeometry& geo, double Phi, bool round_up_mm);

/// The flux the stator is sized for: B_r pi r_m^2 (remanence) or B_m pi r_m^2.
double stator_flux(const DesignSettings& s, double r_m, double B_m);

/// Move @p v along the family of designs with the same (r, g, r_m) (same g, J and u = l B_g) to
/// the B_g that @p s.family asks for (T5.32). Returns @p v unchanged for FamilyRule::None or
/// when the family has no admissible member other than v.
DesignVariables apply_family_rule(const DesignSettings& s, const DesignVariables& v);

/// Index into @p f (row-major (r, g, r_m) [m], n points) of the design chosen by s.selection
/// (T5.31). Points outside s.limits are ignored unless all are outside. Throws std::invalid_argument if f is empty.
std::size_t select_index(const DesignSettings& s, const std::vector<double>& f);

/// The selected design after the paper's manufacturing rounding (T5.33): r, r_m, l, l_m up and g
/// to the nearest whole millimetre (r_m <= r, g > c kept), then the forward circuit (T5.28) gives B_g, the
/// working point and F at the design's J; J_required is the current density that gives F = F_N
/// there (rounded up to 0.1 A/mm^2 when round_to_mm).
struct RoundedDesign {
  CircuitGeometry geo;            ///< rounded geometry, J = J_required
  ForwardResult at_design_J;      ///< forward circuit at the unrounded design's J
  ForwardResult at_required_J;    ///< forward circuit at J_required
  double J_required = 0;
  bool feasible = false;          ///< J_required <= J_max and P <= P_max
  std::string note;
};
RoundedDesign round_design(const DesignSettings& s, const CircuitDesign& d);

/// The [cvca] geometry of a design, unsnapped: geometry @p geo, stator @p st, everything else
/// from candidate_template(s) (the case's magnetisation, current direction, c_in and x; the
/// settings' c, s, N and materials). Prefer candidate_geometry() (candidate_geometry.hpp), which
/// also snaps and sizes the stator; this is its assembly step without snapping.
mesh::CvcaParams to_cvca_params(const DesignSettings& s, const CircuitGeometry& geo, const StatorSizing& st);

/// The geometry of an evaluated (inverse-model) design.
CircuitGeometry geometry_of(const CircuitDesign& d);

}  // namespace vca::design
