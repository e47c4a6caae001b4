#pragma once
// Stator sizing by FEA (docs/theory.md 5.9, (T5.40)): the stator thicknesses x1 (bottom plate),
// x2 (outer shell; with r and g fixed it is the outer radius R_A = r + g + x2) and x3 (lower
// yoke) of one candidate are chosen to minimise the iron volume
//
//   V_iron = pi R_A^2 x1 + pi r^2 (x3 + l) + pi (R_A^2 - (r + g)^2)(L_A - x1)        (T5.40)
//
// subject to, at every screening position at the rated current (the FEA screening of `vca
// verify`, verify_candidates, T5.36):
//   c_sat = (max_x max_R f_R - (t - saturation_margin)) / t <= 0   the one saturation verdict
//           (T3.16) with a margin: f_R the region's volume fraction above the knee, t the
//           threshold; f_R <= t is exactly "not saturated";
//   c_F   = (F_floor - min_x F_dir) / F_N <= 0                     the force requirement:
//           F_floor = F_N when the start meets it, else F_min,0 - force_slack |F_min,0|
//           (sizing must not cost force it does not have; the force itself is space mapping's
//           job, 5.9; the slack, 0.2 %, is the mesh noise of F between stators, without it the
//           start's own force is a hair from infeasible for every other stator);
// and the bounds x1, x2 in [min_thickness, max_thickness], x3 in [max(min_thickness, s - l_m),
// max_thickness] (the coil must clear the plate), R_A <= R_A_max when given.
//
// Solver: NLopt COBYLA (Powell 1994). Derivative-free and constrained: each evaluation is an
// FEA screening sweep whose constraints are noisy in the mesh (the mesh is rebuilt for every
// geometry, so f_R and F move by mesh-topology noise of ~1e-3 between neighbouring thicknesses),
// so finite-difference gradients for SLSQP would be unreliable at small steps and cost 3 extra
// FEA sweeps per gradient; COBYLA needs one sweep per iteration. V_iron is closed form. Thicknesses are
// snapped to `grid` before the FEA (one mesh per grid point, cached), and the best FEASIBLE point
// visited is returned (COBYLA's last iterate may violate a constraint slightly). Deterministic.
#include <cstddef>
#include <string>
#include <vector>

#include <vca/design/settings.hpp>
#include <vca/design/verify.hpp>

namespace vca::design {

struct StatorSizingOptions {
  std::size_t max_evaluations = 40;  ///< COBYLA function evaluations (each one FEA sweep), 1..500
  double initial_step = 1e-3;        ///< COBYLA's initial step [m]
  double xtol = 0.05e-3;             ///< stop when a step changes the thicknesses by less [m]
  double grid = 0.01e-3;             ///< thicknesses snapped to this before the FEA [m]
  double min_thickness = 1e-3;       ///< [m]
  double max_thickness = 40e-3;      ///< [m]
  double R_A_max = 0;                ///< outer radius bound [m]; 0 = none
  /// Required distance below the saturation threshold, as a volume fraction (0.01: 1 % of the
  /// region's volume), so that the final check with the full verify settings also passes.
  double saturation_margin = 0.01;
  /// Relative force the sizing may lose when the start misses F_N (F_floor = F_min,0 - slack |F_min,0|).
  double force_slack = 0.002;
  VerifyOptions screening;           ///< the FEA of each evaluation (positions, mesh, currents)
};

/// One FEA evaluation of the sizing loop.
struct StatorEvaluation {
  std::size_t evaluation = 0;    ///< 1-based
  double x1 = 0, x2 = 0, x3 = 0; ///< [m] (snapped)
  double V_iron = 0;             ///< [m^3]
  double sat_fraction = 0;       ///< max_x max_R f_R
  std::string sat_region;
  double sat_margin = 0;         ///< t - sat_fraction (>= 0: the verdict passes)
  double F_min = 0;              ///< [N]
  double c_sat = 0, c_F = 0;     ///< the constraint values (<= 0 feasible)
  bool feasible = false;
  std::string status;            ///< ok | positions_failed | failed
  double wall_s = 0;
};

struct StatorSizingResult {
  VerifyCandidate start, best;          ///< best = the smallest V_iron among the feasible points (start if none)
  CandidateVerdict start_verdict, best_verdict;  ///< by the screening settings
  double V_start = 0, V_best = 0;       ///< [m^3]
  double F_floor = 0;                   ///< [N]
  bool feasible = false;                ///< a feasible point was found
  std::vector<StatorEvaluation> history;  ///< every COBYLA evaluation in order (cache hits included)
  std::size_t iterations = 0;           ///< COBYLA evaluations
  std::size_t fea_evaluations = 0;      ///< distinct FEA sweeps (the start included)
  std::string stop_reason;              ///< NLopt's result code
};

/// (T5.40) Iron volume of a [cvca]: bottom plate, lower yoke, pole and shell [m^3].
double iron_volume(const mesh::CvcaParams& p);

/// The candidate with stator @p x1, @p x2, @p x3 [m] (label and index kept; warnings of the
/// original geometry dropped, a note added).
VerifyCandidate with_stator(const VerifyCandidate& c, double x1, double x2, double x3);

/// Size the stator of @p start (T5.40). InputError for max_evaluations outside 1..500 or bad
/// bounds. A failing FEA evaluation counts as infeasible; the loop goes on.
StatorSizingResult size_stator_by_fea(const DesignSettings& s, const VerifyCandidate& start,
                                      const StatorSizingOptions& options);

}  // namespace vca::design
