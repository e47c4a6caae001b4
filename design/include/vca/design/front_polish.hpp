#pragma once
// Front polishing (docs/theory.md (T5.39)): NSGA-II's last front, moved onto the Pareto front and
// spread along it by local scalarised solves with NLopt's COBYLA.
//
// NSGA-II converges to the front slowly in its last digits and leaves gaps (theory 5.3 item 10,
// performance "NSGA-II"): at the paper's settings its front holds 98.3-99.5 % of the exact
// front's hypervolume. Three steps close that:
//  1. every member: the augmented achievement scalarising function (Wierzbicki 1980) with the
//     member's own objectives as reference point z,
//        min_x max_k (f_k(x) - z_k)/s_k + rho sum_k (f_k(x) - z_k)/s_k,  g_j(x) <= 0,
//     solved as min t + rho sum_k (f_k - z_k)/s_k over (x, t) with (f_k(x) - z_k)/s_k <= t; the
//     result dominates or equals the member;
//  2. both ends, by continuation: from the end point b and the nearest point a at least one step
//     (5 target spacings) behind it, the reference point b + w (b - a) is solved for as in 1,
//     started from the extrapolated variables; a failed, dominated or too short step is retried
//     from b with the step halved twice, after which the end is reached (a bound or the region
//     of interest);
//  3. gaps: the set, ordered along the front by objective 0, is walked; where two neighbours are
//     more than 1.5 target spacings apart (normalised objective distance; spacing = front length
//     / (points - 1)), reference points interpolated between them are solved for as in 1, started
//     from the interpolated variables. Then the set is thinned to the target size by dropping,
//     one at a time, the interior point with the smallest sum of distances to its neighbours.
// Steps 2 and 3 assume a front that is a curve (true of the CVCA problem, theory 5.3 item 10, and of
// every 2-objective problem); on a surface it is a heuristic that only adds points.
//
// s_k is the range of objective k over the NSGA-II front. Each solve keeps the best FEASIBLE
// point it visits (COBYLA's last iterate may be slightly infeasible). COBYLA is deterministic and
// each solve writes its own slot, so the result is the same bit for bit for any thread count.
#include <cstddef>
#include <vector>

#include <vca/design/nsga2.hpp>

namespace vca::design {

struct FrontPolishOptions {
  /// Size of the polished front; 0 = the number of NSGA-II front members.
  std::size_t points = 0;
  /// Objective evaluations per scalarised solve (COBYLA's maxeval).
  std::size_t evaluations_per_solve = 400;
  /// A point is feasible when its violation is <= this (the NSGA-II's constraint tolerance).
  double constraint_tolerance = 1e-6;
  /// Augmentation weight rho of the scalarising function.
  double rho = 1e-4;
  /// Threads for the independent solves of steps 1-3 (0 = default_thread_count()).
  unsigned threads = 1;
};

struct FrontPolishResult {
  std::size_t n_var = 0, n_obj = 0;
  std::vector<double> x;  ///< polished front, row-major n x n_var; feasible, mutually non-dominated
  std::vector<double> f;  ///< its objectives, n x n_obj
  std::size_t solves = 0;       ///< scalarised solves in all
  std::size_t evaluations = 0;  ///< objective evaluations in all
  std::size_t improved = 0;     ///< members that moved (step 1)
  std::size_t extended = 0;     ///< points added beyond the ends (step 2)
  std::size_t inserted = 0;     ///< gap points kept before thinning (step 3)
  std::size_t failed = 0;       ///< solves that found no feasible point (their start is kept)
};

/// Polish the feasible non-dominated members @p front of @p nsga (indices into its population).
/// Throws std::invalid_argument if @p front is empty.
FrontPolishResult polish_front(const MooProblem& problem, const Nsga2Result& nsga,
                               const std::vector<std::size_t>& front, const FrontPolishOptions& options);

}  // namespace vca::design
