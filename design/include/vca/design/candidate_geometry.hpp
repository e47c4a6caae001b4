#pragma once
// The one mapping from a design (r, g, r_m, l_m, l, J) to a complete, buildable [cvca] geometry
// (docs/theory.md 5.6, "Candidate mapping"): everything the design variables do not fix comes
// from a template (the case: magnetisation, current direction, materials, N, c, c_in, s, x), the
// stator by the flux rule (T5.30) with the settings' B_limit, stator_flux and safety factor, and
// every length snapped to a grid so that no sliver and no round-off failure of x3 + l_m >= s can
// appear. `vca optimize` (optimize.json's [cvca]) and `vca verify` (every candidate) use it.
//
// Also here: the [cvca] text of a geometry (cvca_toml_text) and the analytic model's prediction
// for a geometry (analytic_prediction), which the FEA verification compares with.
#include <string>
#include <vector>

#include <vca/design/candidate.hpp>
#include <vca/design/circuit.hpp>
#include <vca/design/settings.hpp>
#include <vca/mesh/cvca.hpp>

namespace vca::design {

/// What a candidate takes from the case beyond its design variables.
struct CandidateTemplate {
  /// The case's [cvca] (or defaults): magnetisation `direction`, `coil_sign`, materials, N, c,
  /// c_in, s and x are copied into every candidate; x1..x3 only with keep_stator. Its r, g,
  /// r_m, l_m, l and J are ignored (they come from the design).
  mesh::CvcaParams base;
  double grid = 1e-6;          ///< every length is snapped to a multiple of this [m] (1 um)
  double stator_grid = 0;      ///< x1..x3 rounded *up* to a multiple of this [m]; 0: grid
  /// true: use base.x1..x3 (snapped to grid) instead of the flux rule. For the case's own design,
  /// whose stator was chosen by its author (cases/paper_cvca.toml: 6, 5, 6 mm "by experience"
  /// against the rule's 6.5, 4.39, 6.5 mm): verifying *that* design must mesh *that* stator. A
  /// kept stator thinner than the rule draws a warning.
  bool keep_stator = false;
  /// Features (l, g - c, x1, x2, x3, and r - r_m, c_in, c_out, the plate-to-coil clearance
  /// x3 + l_m - s when nonzero) thinner than this get a warning: the mesher has to refine there.
  /// Pass the local mesh size; the default is 0.5 mm.
  double feature_warn = 0.5e-3;
  /// Close slivers the design itself would leave (not only round-off ones): an air ring
  /// r - r_m beside the magnet thinner than feature_warn is filled (r_m = r; NSGA-II's front
  /// approaches g7, r_m = r, from below: 650 of 918 rows of the paper's pareto.csv have a ring
  /// of 1 um to 0.5 mm), and a flux-rule x3 leaving a plate-to-coil clearance below feature_warn
  /// is raised. Each adjustment is reported in warnings. false: mesh the design as given.
  bool close_slivers = true;
};

/// The template of a design optimised with @p s: base = the case's [cvca] (s.case_cvca) or
/// the defaults, with the optimisation's c, s, N and materials (s.spec, s.*_material) so the
/// candidate is the design that was optimised; c_in from the case when its c equals s.spec.c,
/// else c/2; x clamped to [0, s]; grid 1 um, flux-rule stator.
CandidateTemplate candidate_template(const DesignSettings& s);

struct CandidateGeometry {
  mesh::CvcaParams cvca;     ///< complete [cvca]; cvca.validate() says whether it can be built
  StatorSizing stator;       ///< the stator built: x1..x3 as in cvca, Phi, B_core, R_A, L_A
  StatorSizing rule;         ///< the flux rule (T5.30) before snapping (for reports)
  std::vector<std::string> warnings;  ///< thin features, adjustments, mismatches, in words
};

/// Map design geometry @p geo (r, g, r_m, l_m, l [m], J [A/m^2]) to a [cvca] by template @p t:
///  - r, g, r_m, l_m, l and the template's c, c_in, s, x snapped to the nearest grid point;
///    with close_slivers, r_m = r when 0 < r - r_m < feature_warn;
///  - x1, x2 by the flux rule (T5.30) for stator_safety_factor x Phi, Phi = stator_flux(s,
///    r_m, B_m of the snapped geometry on the magnet line (T5.28)), rounded up to stator_grid;
///    x3 = max(x1, s - l_m) rounded up; so B <= B_limit / stator_safety_factor in plate and shell;
///  - x3 raised so that x3 + l_m >= s holds exactly (on the grid), and, for a flux-rule stator with close_slivers,
///    raised further when the plate-to-coil clearance x3 + l_m - s would be a sliver (nonzero but
///    below feature_warn): to feature_warn (rounded up);
///  - J = geo.J (current_given = false).
/// Does not throw for an unbuildable design (e.g. g <= c): call cvca.validate(). Throws
/// InputError if s.stator_safety_factor or a grid is not positive.
CandidateGeometry candidate_geometry(const DesignSettings& s, const CandidateTemplate& t, const CircuitGeometry& geo);

/// The design variables of a [cvca]: r, g, r_m, l_m, l and J (from I when the current is given:
/// J = I N / ((g - c)(l + s))).
CircuitGeometry circuit_geometry(const mesh::CvcaParams& p);

/// The case's own [cvca] design through the mapping: template = @p cvca as it is (its c, s, N
/// even if [design] differs), keep_stator = true, close_slivers = false (meshed as written, thin
/// features only reported), its I_A kept when given. For a case whose
/// lengths lie on the grid the result equals @p cvca (tested on cases/paper_cvca.toml).
CandidateGeometry case_candidate(const DesignSettings& s, const mesh::CvcaParams& cvca,
                                 double feature_warn = 0.5e-3);

/// The [cvca] section text (case-file units) of @p p: every key load_case reads, so that
/// `[case]` + this text reproduces @p p (lengths on a 1e-12 mm decimal grid exactly):
/// r_mm, g_mm, r_m_mm, l_m_mm, l_mm, c_mm, c_in_mm, s_mm, N, J_A_per_mm2 or I_A, x1_mm, x2_mm,
/// x3_mm, x_mm, the three materials, magnetisation ("+z", "-z", "+r", "-r" or degrees) and
/// current_direction ("+phi", "-phi").
std::string cvca_toml_text(const mesh::CvcaParams& p);

/// The analytic model of a built geometry, for the FEA/analytic ratios: the forward circuit
/// (T5.28) of @p p with the magnet on s.line, s.spec.rho, and p's own c, s, N and current.
struct AnalyticPrediction {
  ForwardResult forward;   ///< B_g, H_m, B_m, F (magnitude), P, i_w, V, R at p's current
  /// Sign of the axial force the FEA should show: +1 when the magnet points -z and the current
  /// +phi (cases/paper_cvca.toml), -1 for +z or -phi alone, 0 for a radial magnet.
  double force_sign = 0;
  double F_signed = 0;     ///< force_sign * forward.F [N]: F_fea / F_signed is the ratio
  double B_g = 0;          ///< forward.B_g [T], the gap flux density at the pole's side (T5.6)
};
AnalyticPrediction analytic_prediction(const DesignSettings& s, const mesh::CvcaParams& p);

}  // namespace vca::design
