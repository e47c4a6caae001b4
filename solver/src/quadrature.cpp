#include <vca/solver/quadrature.hpp>

#include <cmath>
#include <map>
#include <mutex>
#include <numbers>
#include <stdexcept>

namespace vca::solver {

namespace {

// Orbits of a symmetric rule: centroid, (a, a, 1 - 2a) with its 3 permutations, (a, b, c) with 6.
void add_centroid(TriangleRule& r, double w) { r.points.push_back({1.0 / 3, 1.0 / 3, w / 2}); }
void add_orbit3(TriangleRule& r, double a, double w) {
  const double b = 1 - 2 * a;
  r.points.push_back({a, a, w / 2});
  r.points.push_back({b, a, w / 2});
  r.points.push_back({a, b, w / 2});
}
void add_orbit6(TriangleRule& r, double a, double b, double w) {
  const double c = 1 - a - b;
  const double p[6][2] = {{a, b}, {b, a}, {b, c}, {c, b}, {c, a}, {a, c}};
  for (const auto& q : p) r.points.push_back({q[0], q[1], w / 2});
}

// Weights below are normalised to sum 1 (then halved for the reference area). Values: Dunavant,
// "High degree efficient symmetrical Gaussian quadrature rules for the triangle", IJNME 21 (1985);
// Radon's 7-point rule in closed form. Exactness is checked monomial by monomial in
// tests/solver/test_quadrature.cpp.
TriangleRule make_rule(int degree) {
  TriangleRule r;
  switch (degree) {
    case 1:
      r.degree = 1;
      add_centroid(r, 1.0);
      break;
    case 2:
      r.degree = 2;
      add_orbit3(r, 1.0 / 6, 1.0 / 3);
      break;
    case 3:
    case 4:
      r.degree = 4;
      add_orbit3(r, 0.44594849091596488632, 0.22338158967801146570);
      add_orbit3(r, 0.091576213509770743460, 0.10995174365532186764);
      break;
    case 5: {
      r.degree = 5;
      const double s = std::sqrt(15.0);
      add_centroid(r, 9.0 / 40);
      add_orbit3(r, (6 - s) / 21, (155 - s) / 1200);
      add_orbit3(r, (6 + s) / 21, (155 + s) / 1200);
      break;
    }
    case 6:
      r.degree = 6;
      add_orbit3(r, 0.063089014491502228340, 0.050844906370206816921);
      add_orbit3(r, 0.24928674517091042129, 0.11678627572637936603);
      add_orbit6(r, 0.053145049844816947353, 0.31035245103378440542, 0.082851075618373575194);
      break;
    default: {
      // Collapsed product rule exact to 2n - 2 >= degree.
      const int n = (degree + 3) / 2;
      r = collapsed_rule(n);
      r.degree = degree;
      break;
    }
  }
  return r;
}

}  // namespace

const TriangleRule& triangle_rule(int degree) {
  if (degree < 1) throw std::invalid_argument("triangle_rule: degree must be >= 1");
  static std::mutex mutex;
  static std::map<int, TriangleRule> cache;
  std::lock_guard lock(mutex);
  auto it = cache.find(degree);
  if (it == cache.end()) it = cache.emplace(degree, make_rule(degree)).first;
  return it->second;  // std::map nodes are stable: the reference stays valid
}

// Nodes are the roots of P_n, found by Newton's method from Chebyshev-like initial guesses;
// w_i = 2 / ((1 - x_i^2) P_n'(x_i)^2).
LineRule gauss_legendre(int n) {
  if (n < 1) throw std::invalid_argument("gauss_legendre: n must be >= 1");
  LineRule rule;
  rule.x.resize(static_cast<std::size_t>(n));
  rule.w.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    double x = -std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
    double dp = 1;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1, p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      if (n == 1) p0 = 1;
      dp = n * (x * p1 - p0) / (x * x - 1);
      const double dx = p1 / dp;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    // Recompute the derivative at the converged root.
    double p0 = 1, p1 = x;
    for (int k = 2; k <= n; ++k) {
      const double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
      p0 = p1;
      p1 = p2;
    }
    dp = n == 1 ? 1.0 : n * (x * p1 - p0) / (x * x - 1);
    rule.x[static_cast<std::size_t>(i)] = x;
    rule.w[static_cast<std::size_t>(i)] = 2.0 / ((1 - x * x) * dp * dp);
  }
  return rule;
}

// (u, v) in [0,1]^2 -> (xi, eta) = (u (1 - v), v), Jacobian (1 - v).
TriangleRule collapsed_rule(int n) {
  const LineRule g = gauss_legendre(n);
  TriangleRule r;
  r.degree = 2 * n - 2;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double u = 0.5 * (g.x[static_cast<std::size_t>(i)] + 1);
      const double v = 0.5 * (g.x[static_cast<std::size_t>(j)] + 1);
      const double w = 0.25 * g.w[static_cast<std::size_t>(i)] * g.w[static_cast<std::size_t>(j)] * (1 - v);
      r.points.push_back({u * (1 - v), v, w});
    }
  return r;
}

}  // namespace vca::solver
