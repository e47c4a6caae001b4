#include <vca/design/nondominated.hpp>

#include <algorithm>
#include <iterator>
#include <limits>
#include <map>
#include <numeric>
#include <stdexcept>

namespace vca::design {

bool dominates(const double* a, const double* b, std::size_t m) {
  bool strict = false;
  for (std::size_t k = 0; k < m; ++k) {
    if (a[k] > b[k]) return false;
    if (a[k] < b[k]) strict = true;
  }
  return strict;
}

namespace {

// One front's "does any member dominate p" structure. Points arrive in lexicographic order, so
// every earlier member q has q_1 <= p_1 and (after duplicates are grouped) q != p; q dominates p
// iff q_2 <= p_2, ..., q_m <= p_m.
//   m = 2: keep min q_2.
//   m = 3: keep the 2-D staircase of (q_2, q_3): keys q_2 increasing, values q_3 strictly
//          decreasing; p is dominated iff the entry with the largest key <= p_2 has value <= p_3.
//   m > 3: keep the members and test them one by one.
class FrontIndex {
 public:
  FrontIndex(const std::vector<double>& f, std::size_t m) : f_(f), m_(m) {}

  bool dominated(std::size_t p) const {
    const double* x = &f_[p * m_];
    if (m_ == 2) return min2_ <= x[1];
    if (m_ == 3) {
      auto it = stair_.upper_bound(x[1]);
      if (it == stair_.begin()) return false;
      return std::prev(it)->second <= x[2];
    }
    for (std::size_t q : members_) {
      const double* y = &f_[q * m_];
      bool all = true;
      for (std::size_t k = 1; k < m_ && all; ++k) all = y[k] <= x[k];
      if (all) return true;
    }
    return false;
  }

  void insert(std::size_t p) {
    const double* x = &f_[p * m_];
    if (m_ == 2) {
      min2_ = std::min(min2_, x[1]);
      return;
    }
    if (m_ == 3) {
      auto it = stair_.upper_bound(x[1]);
      if (it != stair_.begin() && std::prev(it)->second <= x[2]) return;  // redundant
      // Remove the entries that (x_2, x_3) weakly dominates: keys >= x_2 with values >= x_3.
      auto lo = stair_.lower_bound(x[1]);
      auto hi = lo;
      while (hi != stair_.end() && hi->second >= x[2]) ++hi;
      stair_.erase(lo, hi);
      stair_.emplace(x[1], x[2]);
      return;
    }
    members_.push_back(p);
  }

 private:
  const std::vector<double>& f_;
  std::size_t m_;
  double min2_ = std::numeric_limits<double>::infinity();
  std::map<double, double> stair_;
  std::vector<std::size_t> members_;
};

// ENS-BS on the points in @p idx (unconstrained Pareto ranking). Returns fronts of indices.
std::vector<std::vector<std::size_t>> pareto_fronts(const std::vector<double>& f, std::size_t m,
                                                    std::vector<std::size_t> idx) {
  std::vector<std::vector<std::size_t>> fronts;
  if (idx.empty()) return fronts;
  if (m < 2) throw std::invalid_argument("nondominated_fronts: need at least 2 objectives");
  auto lex_less = [&](std::size_t a, std::size_t b) {
    const double* x = &f[a * m];
    const double* y = &f[b * m];
    for (std::size_t k = 0; k < m; ++k) {
      if (x[k] < y[k]) return true;
      if (x[k] > y[k]) return false;
    }
    return a < b;
  };
  auto same = [&](std::size_t a, std::size_t b) {
    return std::equal(&f[a * m], &f[a * m] + m, &f[b * m]);
  };
  std::sort(idx.begin(), idx.end(), lex_less);
  std::vector<FrontIndex> index;
  std::size_t prev = idx.front();
  std::size_t prev_front = 0;
  for (std::size_t n = 0; n < idx.size(); ++n) {
    const std::size_t p = idx[n];
    std::size_t k;
    if (n > 0 && same(p, prev)) {
      k = prev_front;  // an exact duplicate shares its twin's front and adds nothing to it
    } else {
      // Smallest k whose front does not dominate p; "dominated by front k" is monotone in k.
      std::size_t lo = 0, hi = index.size();
      while (lo < hi) {
        const std::size_t mid = (lo + hi) / 2;
        if (index[mid].dominated(p))
          lo = mid + 1;
        else
          hi = mid;
      }
      k = lo;
      if (k == index.size()) {
        index.emplace_back(f, m);
        fronts.emplace_back();
      }
      index[k].insert(p);
    }
    fronts[k].push_back(p);
    prev = p;
    prev_front = k;
  }
  for (auto& fr : fronts) std::sort(fr.begin(), fr.end());
  return fronts;
}

}  // namespace

std::vector<std::vector<std::size_t>> nondominated_fronts(const std::vector<double>& f,
                                                          std::size_t m,
                                                          const std::vector<double>& violation,
                                                          double feasible_tol) {
  const std::size_t n = m ? f.size() / m : 0;
  std::vector<std::size_t> feasible, infeasible;
  for (std::size_t i = 0; i < n; ++i) {
    if (violation.empty() || violation[i] <= feasible_tol)
      feasible.push_back(i);
    else
      infeasible.push_back(i);
  }
  auto fronts = pareto_fronts(f, m, std::move(feasible));
  // Infeasible points: by violation, smaller first; equal violations share a front.
  std::stable_sort(infeasible.begin(), infeasible.end(),
                   [&](std::size_t a, std::size_t b) { return violation[a] < violation[b]; });
  for (std::size_t i = 0; i < infeasible.size(); ++i) {
    if (i == 0 || violation[infeasible[i]] != violation[infeasible[i - 1]]) fronts.emplace_back();
    fronts.back().push_back(infeasible[i]);
  }
  return fronts;
}

std::vector<std::size_t> nondominated_subset(const std::vector<double>& f, std::size_t m,
                                             const std::vector<std::size_t>& idx) {
  auto fronts = pareto_fronts(f, m, idx);
  return fronts.empty() ? std::vector<std::size_t>{} : fronts.front();
}

std::vector<double> crowding_distance(const std::vector<double>& f, std::size_t m,
                                      const std::vector<std::size_t>& front) {
  const std::size_t n = front.size();
  std::vector<double> d(n, 0.0);
  if (n <= 2) {
    std::fill(d.begin(), d.end(), std::numeric_limits<double>::infinity());
    return d;
  }
  std::vector<std::size_t> order(n);
  for (std::size_t k = 0; k < m; ++k) {
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      const double fa = f[front[a] * m + k], fb = f[front[b] * m + k];
      return fa < fb || (fa == fb && front[a] < front[b]);
    });
    const double lo = f[front[order.front()] * m + k];
    const double hi = f[front[order.back()] * m + k];
    d[order.front()] = d[order.back()] = std::numeric_limits<double>::infinity();
    if (!(hi > lo)) continue;
    for (std::size_t j = 1; j + 1 < n; ++j)
      d[order[j]] += (f[front[order[j + 1]] * m + k] - f[front[order[j - 1]] * m + k]) / (hi - lo);
  }
  return d;
}

}  // namespace vca::design
