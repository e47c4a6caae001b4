// Non-dominated sorting (T5.20)-(T5.22) against the textbook O(M N^2) definition, crowding
// distance by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include <vca/design/nondominated.hpp>
#include <vca/design/rng.hpp>

using namespace vca::design;

namespace {
// Rank by definition: front k = points not dominated by any point outside fronts 0..k-1.
std::vector<std::size_t> brute_ranks(const std::vector<double>& f, std::size_t m,
                                     const std::vector<double>& v, double tol) {
  const std::size_t n = f.size() / m;
  auto cdom = [&](std::size_t a, std::size_t b) {  // Deb's constrained domination
    const bool fa = v.empty() || v[a] <= tol, fb = v.empty() || v[b] <= tol;
    if (fa && !fb) return true;
    if (!fa && fb) return false;
    if (!fa && !fb) return v[a] < v[b];
    return dominates(&f[a * m], &f[b * m], m);
  };
  std::vector<std::size_t> rank(n, SIZE_MAX);
  std::size_t assigned = 0, k = 0;
  while (assigned < n) {
    std::vector<std::size_t> cur;
    for (std::size_t i = 0; i < n; ++i) {
      if (rank[i] != SIZE_MAX) continue;
      bool dominated = false;
      for (std::size_t j = 0; j < n && !dominated; ++j)
        dominated = j != i && rank[j] == SIZE_MAX && cdom(j, i);
      if (!dominated) cur.push_back(i);
    }
    for (std::size_t i : cur) rank[i] = k;
    assigned += cur.size();
    ++k;
  }
  return rank;
}

std::vector<std::size_t> ranks_of(const std::vector<std::vector<std::size_t>>& fronts, std::size_t n) {
  std::vector<std::size_t> r(n, SIZE_MAX);
  for (std::size_t k = 0; k < fronts.size(); ++k)
    for (std::size_t i : fronts[k]) r[i] = k;
  return r;
}
}  // namespace

TEST(Dominates, Definition) {
  const double a[] = {1, 2}, b[] = {1, 3}, c[] = {0, 4};
  EXPECT_TRUE(dominates(a, b, 2));
  EXPECT_FALSE(dominates(b, a, 2));
  EXPECT_FALSE(dominates(a, a, 2));  // equal vectors do not dominate
  EXPECT_FALSE(dominates(a, c, 2));
  EXPECT_FALSE(dominates(c, a, 2));
}

TEST(NondominatedFronts, MatchesDefinitionOnRandomSets) {
  Rng rng(11);
  for (std::size_t m : {2u, 3u, 4u}) {
    for (int trial = 0; trial < 60; ++trial) {
      const std::size_t n = 1 + rng.below(120);
      std::vector<double> f(n * m);
      // Coarse values force ties and exact duplicates; fine ones exercise the general case.
      for (double& x : f) x = trial % 3 == 0 ? static_cast<double>(rng.below(4)) : rng.uniform();
      std::vector<double> v;
      if (trial % 2) {
        v.resize(n);
        for (double& x : v) x = rng.uniform() < 0.4 ? static_cast<double>(rng.below(3)) * 0.5 : 0.0;
      }
      const auto fronts = nondominated_fronts(f, m, v, 1e-9);
      std::size_t total = 0;
      for (const auto& fr : fronts) total += fr.size();
      ASSERT_EQ(total, n);
      EXPECT_EQ(ranks_of(fronts, n), brute_ranks(f, m, v, 1e-9)) << "m = " << m << " trial " << trial;
    }
  }
}

TEST(NondominatedFronts, ConstrainedDomination) {
  // Point 0 is better in objectives but infeasible: the feasible ones come first, infeasible ones
  // by violation (equal violations share a front).
  const std::vector<double> f = {0, 0, 1, 1, 2, 0.5, 0, 0, 5, 5};
  const std::vector<double> v = {0.3, 0, 0, 0.1, 0.3};
  const auto fronts = nondominated_fronts(f, 2, v, 1e-6);
  ASSERT_EQ(fronts.size(), 3u);
  EXPECT_EQ(fronts[0], (std::vector<std::size_t>{1, 2}));
  EXPECT_EQ(fronts[1], (std::vector<std::size_t>{3}));
  EXPECT_EQ(fronts[2], (std::vector<std::size_t>{0, 4}));
  // A violation within the tolerance counts as feasible.
  const auto g = nondominated_fronts({0, 0, 1, 1}, 2, {1e-7, 0}, 1e-6);
  EXPECT_EQ(g[0], (std::vector<std::size_t>{0}));
}

TEST(CrowdingDistance, ByHand) {
  // Points on a line (0,4), (1,3), (3,1), (4,0): ranges 4 and 4. Interior point (1,3):
  // (3-0)/4 + (4-1)/4 = 1.5; (3,1): (4-1)/4 + (3-0)/4 = 1.5; extremes infinite.
  const std::vector<double> f = {0, 4, 1, 3, 3, 1, 4, 0};
  const auto d = crowding_distance(f, 2, {0, 1, 2, 3});
  EXPECT_TRUE(std::isinf(d[0]));
  EXPECT_DOUBLE_EQ(d[1], 1.5);
  EXPECT_DOUBLE_EQ(d[2], 1.5);
  EXPECT_TRUE(std::isinf(d[3]));
  // Uneven spacing: (2,2) between (0,4) and (4,0) -> 4/4 + 4/4 = 2 in a 3-point front.
  const auto e = crowding_distance({0, 4, 2, 2, 4, 0}, 2, {0, 1, 2});
  EXPECT_DOUBLE_EQ(e[1], 2.0);
}
