#pragma once
// Pareto ranking for minimisation (docs/theory.md (T5.20)-(T5.22)).
// Objective vectors are stored row-major: point i has objectives f[i*m .. i*m+m-1].
#include <cstddef>
#include <vector>

namespace vca::design {

/// a dominates b: a_k <= b_k for all k and a_k < b_k for at least one k.
bool dominates(const double* a, const double* b, std::size_t m);

/// Non-dominated fronts, best first; each front lists point indices in increasing order.
/// With @p violation (one value per point, >= 0), Deb's constrained domination applies (T5.21):
/// points with violation <= @p feasible_tol are feasible and ranked by Pareto dominance; every
/// feasible point beats every infeasible one; infeasible points are ranked by violation alone
/// (equal violations share a front).
///
/// Algorithm (T5.22): efficient non-dominated sort with binary search over fronts (ENS-BS, Zhang
/// et al., IEEE TEVC 19(2), 2015) on the points in lexicographic order; for m = 2 and m = 3 the
/// "is p dominated by front k" query is answered by a per-front staircase in O(log n), so the
/// sort costs O(n log n log F) (F fronts); for m > 3 by pairwise checks against the front.
std::vector<std::vector<std::size_t>> nondominated_fronts(const std::vector<double>& f,
                                                          std::size_t m,
                                                          const std::vector<double>& violation = {},
                                                          double feasible_tol = 0.0);

/// Indices of the non-dominated points among @p idx (plain Pareto dominance, no constraints),
/// in increasing order. Exact duplicates are all kept.
std::vector<std::size_t> nondominated_subset(const std::vector<double>& f, std::size_t m,
                                             const std::vector<std::size_t>& idx);

/// Crowding distance of each member of @p front (same order as @p front), Deb et al. 2002:
/// the sum over objectives of the normalised gap between the two neighbours in that objective;
/// the extreme points of each objective get +infinity. Ties are ordered by index (deterministic).
std::vector<double> crowding_distance(const std::vector<double>& f, std::size_t m,
                                      const std::vector<std::size_t>& front);

}  // namespace vca::design
