#pragma once
// The exact Pareto front of the CVCA problem (T5.29), derived from the model itself
// (docs/theory.md 5.4), independent of the optimiser: for every gap g the best design has
// r_m = r (constraint g7 active), J as large as J_max and the power limit allow, and B_g at its
// upper limit when the power limit is active. Used to validate the NSGA-II on the real problem
// and drawn in the Pareto plot. Very close to g = c (r of metres) the bound l <= l_max stops u
// from growing: there u = B_g l_max, J as large as allowed, and r_m < r.
#include <optional>
#include <vector>

#include <vca/design/circuit.hpp>
#include <vca/design/cvca_problem.hpp>

namespace vca::design {

struct FrontPoint {
  double g = 0, r = 0, r_m = 0;  ///< [m]; r_m = r unless the l_max bound is active (g -> c)
  DesignVariables var;  ///< one design that attains it (B_g at its largest admissible value)
  bool power_active = false;
};

/// The front point at gap @p g [m], or nothing if no feasible design has this gap.
std::optional<FrontPoint> cvca_front_point(const CircuitSpec& spec, const CvcaBounds& bounds, double g);

/// Objective vectors (r, g, r_m) [m], row-major, of @p samples front points with g spaced
/// uniformly over (c, g_max], kept if inside @p limits.
std::vector<double> cvca_reference_front(const CircuitSpec& spec, const CvcaBounds& bounds,
                                         const ObjectiveLimits& limits, std::size_t samples);

}  // namespace vca::design
