#pragma once
// Seeded Latin-hypercube sampling (McKay, Beckman, Conover 1979; docs/theory.md T7.1) and the
// inverse normal CDF that maps its probabilities to normal deviations.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace vca::uncertainty {

/// n points in the unit cube (0, 1)^d, row-major (point i, dimension j at [i d + j]):
///   u_ij = (pi_j(i) + v_ij) / n,   pi_j a random permutation of 0..n-1, v_ij uniform in (0, 1),
/// so each of the n strata [k/n, (k+1)/n) of every dimension holds exactly one point. The same
/// (n, d, seed) gives the same points on every platform (design::Rng: mt19937_64 with portable
/// distributions). Throws std::invalid_argument for n = 0.
std::vector<double> latin_hypercube(std::size_t n, std::size_t d, std::uint64_t seed);

/// Phi^-1(u), the standard normal quantile, for u in (0, 1): Acklam's rational approximation
/// (relative error 1.15e-9) refined by one Halley step on erfc, which brings it to ~1e-15.
/// Throws std::domain_error outside (0, 1).
double normal_quantile(double u);

}  // namespace vca::uncertainty
