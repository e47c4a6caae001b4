// Hypervolume (T5.23)-(T5.24) against hand-computed cases and an independent brute-force count
// on the grid of the points' own coordinates (exact for boxes anchored at the reference point).
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include <vca/design/hypervolume.hpp>
#include <vca/design/rng.hpp>

using vca::design::hypervolume;

namespace {
// Exact HV by coordinate compression: the union of boxes [p, ref] is a union of grid cells
// whose corners are point coordinates; a cell is covered iff some point is <= its lower corner.
double brute_force_hv(const std::vector<double>& f, const std::vector<double>& ref) {
  const std::size_t m = ref.size(), n = f.size() / m;
  std::vector<std::vector<double>> c(m);
  for (std::size_t k = 0; k < m; ++k) {
    for (std::size_t i = 0; i < n; ++i)
      if (f[i * m + k] < ref[k]) c[k].push_back(f[i * m + k]);
    c[k].push_back(ref[k]);
    std::sort(c[k].begin(), c[k].end());
    c[k].erase(std::unique(c[k].begin(), c[k].end()), c[k].end());
  }
  double vol = 0;
  std::vector<std::size_t> id(m, 0);
  while (true) {
    bool valid = true;
    for (std::size_t k = 0; k < m; ++k) valid = valid && id[k] + 1 < c[k].size();
    if (valid) {
      bool covered = false;
      for (std::size_t i = 0; i < n && !covered; ++i) {
        bool all = true;
        for (std::size_t k = 0; k < m && all; ++k) all = f[i * m + k] <= c[k][id[k]];
        covered = all;
      }
      if (covered) {
        double cell = 1;
        for (std::size_t k = 0; k < m; ++k) cell *= c[k][id[k] + 1] - c[k][id[k]];
        vol += cell;
      }
    }
    std::size_t k = 0;
    while (k < m && ++id[k] >= c[k].size()) id[k++] = 0;
    if (k == m) break;
  }
  return vol;
}
}  // namespace

TEST(Hypervolume, TwoObjectivesByHand) {
  // Points (1,3), (2,2), (3,1), ref (4,4): staircase area = 3*1 + 2*1 + 1*1 ... computed:
  // [1,4]x[3,4] = 3, [2,4]x[2,3] = 2, [3,4]x[1,2] = 1 -> 6.
  EXPECT_DOUBLE_EQ(hypervolume({1, 3, 2, 2, 3, 1}, {4, 4}), 6.0);
  // A dominated point, a duplicate and a point outside the box change nothing.
  EXPECT_DOUBLE_EQ(hypervolume({1, 3, 2, 2, 3, 1, 3, 3, 2, 2, 5, 0.5, 0.5, 4}, {4, 4}), 6.0);
  // One point: a rectangle.
  EXPECT_DOUBLE_EQ(hypervolume({0.5, 0.25}, {1, 1}), 0.5 * 0.75);
  EXPECT_DOUBLE_EQ(hypervolume({}, {1, 1}), 0.0);
}

TEST(Hypervolume, ThreeObjectivesByHand) {
  // One point: a box.
  EXPECT_DOUBLE_EQ(hypervolume({1, 2, 3}, {4, 4, 4}), 3.0 * 2.0 * 1.0);
  // Two boxes (0,0,2) and (2,2,0) in ref (3,3,3): 3*3*1 + 1*1*3 - overlap 1*1*1 = 11.
  EXPECT_DOUBLE_EQ(hypervolume({0, 0, 2, 2, 2, 0}, {3, 3, 3}), 11.0);
  // The three unit-offset points (1,0,0), (0,1,0), (0,0,1) in (2,2,2): each box 1*2*2 = 4,
  // pairwise overlaps 1*1*2 = 2, triple 1: 3*4 - 3*2 + 1 = 7.
  EXPECT_DOUBLE_EQ(hypervolume({1, 0, 0, 0, 1, 0, 0, 0, 1}, {2, 2, 2}), 7.0);
  // Equal third coordinates (zero-thickness slabs) and a dominated point.
  EXPECT_DOUBLE_EQ(hypervolume({0, 1, 1, 1, 0, 1, 1, 1, 1.5}, {2, 2, 2}), (4.0 - 1.0) * 1.0);
}

TEST(Hypervolume, MatchesBruteForceOnRandomSets) {
  vca::design::Rng rng(7);
  for (std::size_t m : {2u, 3u}) {
    for (int trial = 0; trial < 40; ++trial) {
      const std::size_t n = 1 + rng.below(25);
      std::vector<double> f;
      for (std::size_t i = 0; i < n * m; ++i)
        f.push_back(trial % 2 ? rng.uniform() : static_cast<double>(rng.below(6)) / 5.0);  // ties too
      const std::vector<double> ref(m, 1.1);
      const double exact = brute_force_hv(f, ref);
      EXPECT_NEAR(hypervolume(f, ref), exact, 1e-12) << "m = " << m << ", trial " << trial;
    }
  }
}

TEST(Hypervolume, ContinuousFrontConvergesToIntegral) {
  // f2 = 1 - f1 on [0, 1], ref (1, 1): the sampled staircase misses n triangles of area
  // (1/(n-1))^2 / 2, so HV_n = 1/2 - 1/(2(n-1)) exactly.
  const std::size_t n = 1001;
  std::vector<double> f;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = static_cast<double>(i) / (n - 1);
    f.insert(f.end(), {x, 1 - x});
  }
  EXPECT_NEAR(hypervolume(f, {1, 1}), 0.5 - 0.5 / (n - 1), 1e-12);
  // 3-D: the plane x + y + z = 1 sampled on a triangular grid approaches 1/6 - ... from below;
  // ref (1,1,1): exact volume of {x,y,z <= 1} dominated by the simplex face is 1 - 1/6 = 5/6.
  std::vector<double> g;
  const int k = 60;
  for (int i = 0; i <= k; ++i)
    for (int j = 0; i + j <= k; ++j) g.insert(g.end(), {double(i) / k, double(j) / k, double(k - i - j) / k});
  const double hv = hypervolume(g, {1, 1, 1});
  EXPECT_LT(hv, 5.0 / 6.0);
  EXPECT_GT(hv, 5.0 / 6.0 - 3.0 / k);  // the missing staircase is O(1/k)
}

TEST(Hypervolume, RejectsOtherDimensions) {
  EXPECT_THROW(hypervolume({1, 2, 3, 4}, {5, 5, 5, 5}), std::invalid_argument);
}
