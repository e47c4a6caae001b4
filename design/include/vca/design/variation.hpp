#pragma once
// Real-coded variation operators of NSGA-II. docs/theory.md (T5.25)-(T5.26).
#include <vector>

#include <vca/design/rng.hpp>

namespace vca::design {

/// Simulated binary crossover with bounds (Deb & Agrawal 1995, bounded form of Deb's NSGA-II
/// code): each variable is recombined with probability 1/2 (if the parents differ); the spread
/// factor beta_q is drawn from the SBX density with index @p eta, truncated so that the
/// children stay inside [lo, hi] (T5.25). Children overwrite @p c1, @p c2.
void sbx_crossover(const double* p1, const double* p2, double* c1, double* c2, const double* lo,
                   const double* hi, std::size_t n, double eta, Rng& rng);

/// Polynomial mutation with bounds (Deb & Goyal 1996, the bounded form of NSGA-II's code):
/// each variable mutates with probability @p pm by delta_q (hi - lo), delta_q from the
/// polynomial density with index @p eta, shaped so that the result stays in [lo, hi] (T5.26).
void polynomial_mutation(double* x, const double* lo, const double* hi, std::size_t n, double eta,
                         double pm, Rng& rng);

}  // namespace vca::design
