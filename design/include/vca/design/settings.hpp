#pragma once
// Settings of the design study: the case file's [design] section (read by vca_casefile;
// docs/case-format.md, "[design]"). Every default is the paper's value (sections 2.1-2.2,
// Tables 1-2). SI.
#include <array>
#include <map>
#include <optional>
#include <string>

#include <vca/design/circuit.hpp>
#include <vca/design/cvca_problem.hpp>
#include <vca/design/front_polish.hpp>
#include <vca/design/model_correction.hpp>
#include <vca/design/nsga2.hpp>
#include <vca/mesh/cvca.hpp>
#include <vca/mesh/material_spec.hpp>

namespace vca::design {

enum class SelectionRule {
  Knee,        ///< min sum of normalised objectives (farthest below the plane of the extremes)
  Compromise,  ///< min Euclidean distance to the ideal point, normalised objectives
  Nearest,     ///< nearest front point to select_near_mm (e.g. the paper's Table 3)
};
/// How a Pareto design's B_g is fixed along the direction the objectives cannot see
/// (docs/theory.md 5.5): (g, J, u = l B_g) fix r, g, r_m; B_g only changes P, l, l_m.
enum class FamilyRule {
  MinPower,   ///< largest B_g (lowest P), capped at B_limit when P stays within P_max
  MinMagnet,  ///< smallest B_g (shortest magnet) with P <= P_max
  None,       ///< keep the optimiser's B_g
};
/// The flux the stator is sized for (T5.30).
enum class StatorFlux {
  Remanence,     ///< B_r pi r_m^2: the magnet's short-circuit flux, an upper bound of any point on its line
  WorkingPoint,  ///< B_m pi r_m^2 at the design's working point
};

struct DesignSettings {
  std::string file;               ///< case file (for messages)
  CircuitSpec spec;               ///< H_m, B_m, F, s, c, P_max, N, rho
  CvcaBounds bounds;              ///< Table 1
  ObjectiveLimits limits;         ///< region of interest (T5.19a)
  Nsga2Options nsga;              ///< Table 2 (+ hv_reference [m])
  /// Polish NSGA-II's last front onto the Pareto front (T5.39); [design] polish (off by default
  /// until its cost is below a second: it moves the knee selection), polish_evaluations.
  bool polish = false;
  FrontPolishOptions polish_options;
  std::string magnet_material = "ndfeb_n42";
  MagnetLine line;                ///< the magnet's demagnetisation line
  bool working_point_from_line = true;  ///< false: H_m_kA_per_m / B_m_T given in the case
  std::string core_material = "steel_1010";
  std::string coil_material = "copper";
  double B_limit = 1.5;           ///< flux-density limit of the stator iron [T]
  StatorFlux stator_flux = StatorFlux::Remanence;
  /// The stator is sized for this multiple of the flux (T5.30): plate and shell at
  /// B_limit / stator_safety_factor. Case key: [design] stator_safety_factor, >= 1.
  double stator_safety_factor = 1.0;
  /// The case's [cvca], if it has one: the template of every candidate geometry (magnetisation,
  /// current direction, c_in, x), candidate_template() in candidate_geometry.hpp.
  std::optional<mesh::CvcaParams> case_cvca;
  SelectionRule selection = SelectionRule::Knee;
  std::array<double, 3> select_near{15e-3, 5e-3, 15e-3};  ///< (r, g, r_m) [m]
  bool round_to_mm = true;        ///< manufacturing rounding of the selected design (paper, Table 3)
  FamilyRule family = FamilyRule::MinPower;
  /// Space-mapping correction of the circuit (T5.41-T5.43), set by `vca refine`; the identity
  /// (default, not a case key) is the paper's model.
  ModelCorrection correction;
};

}  // namespace vca::design
