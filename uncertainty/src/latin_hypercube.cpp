// Latin-hypercube sampling and the normal quantile (docs/theory.md T7.1).
#include <vca/uncertainty/latin_hypercube.hpp>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <vca/design/rng.hpp>

namespace vca::uncertainty {

// (T7.1) u_ij = (pi_j(i) + v_ij) / n. The permutations are Fisher-Yates shuffles drawn
// dimension by dimension, then the jitters v_ij point by point, all from one mt19937_64 stream
// seeded with `seed`: the points depend on (n, d, seed) only. v_ij = 0 has probability 2^-53;
// it is replaced by 0.5 so that u stays inside the open interval the normal quantile needs.
std::vector<double> latin_hypercube(std::size_t n, std::size_t d, std::uint64_t seed) {
  if (n == 0) throw std::invalid_argument("latin_hypercube: no samples");
  design::Rng rng(seed);
  std::vector<std::size_t> perm(n * d);
  for (std::size_t j = 0; j < d; ++j) {
    std::vector<std::size_t> p(n);
    for (std::size_t i = 0; i < n; ++i) p[i] = i;
    for (std::size_t i = n - 1; i > 0; --i) std::swap(p[i], p[static_cast<std::size_t>(rng.below(i + 1))]);
    for (std::size_t i = 0; i < n; ++i) perm[i * d + j] = p[i];
  }
  std::vector<double> u(n * d);
  for (std::size_t k = 0; k < n * d; ++k) {
    double v = rng.uniform();
    if (v == 0) v = 0.5;
    u[k] = (static_cast<double>(perm[k]) + v) / static_cast<double>(n);
  }
  return u;
}

// Acklam's algorithm (P. J. Acklam, "An algorithm for computing the inverse normal cumulative
// distribution function", 2003): rational approximations in the central region
// |u - 1/2| <= 0.47575 and in the tails (in q = sqrt(-2 ln u)), relative error < 1.15e-9; then
// one Halley step x -= e / (1 + x e / 2), e = (Phi(x) - u) sqrt(2 pi) exp(x^2 / 2), with
// Phi(x) = erfc(-x / sqrt 2) / 2.
double normal_quantile(double u) {
  if (!(u > 0 && u < 1)) throw std::domain_error("normal_quantile: probability outside (0, 1)");
  static constexpr double a[] = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
                                 1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
  static constexpr double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                                 6.680131188771972e+01,  -1.328068155288572e+01};
  static constexpr double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                                 -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
  static constexpr double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                                 3.754408661907416e+00};
  constexpr double lo = 0.02425;
  double x;
  if (u < lo || u > 1 - lo) {
    const double q = std::sqrt(-2 * std::log(u < lo ? u : 1 - u));
    x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
    if (u > 1 - lo) x = -x;
  } else {
    const double q = u - 0.5, r = q * q;
    x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
  }
  const double e = 0.5 * std::erfc(-x / std::numbers::sqrt2) - u;
  const double g = e * std::sqrt(2 * std::numbers::pi) * std::exp(0.5 * x * x);
  return x - g / (1 + 0.5 * x * g);
}

}  // namespace vca::uncertainty
