// Sample statistics (docs/theory.md T7.3-T7.5).
#include <vca/uncertainty/statistics.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include <Eigen/Dense>

namespace vca::uncertainty {

// (T7.3) Type-7 quantile: h = (n - 1) q, x_(floor h) + (h - floor h)(x_(floor h + 1) - x_(floor h)).
double quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const double h = static_cast<double>(v.size() - 1) * std::clamp(q, 0.0, 1.0);
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (h - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

// (T7.4) Wilson: (p + z^2/2n -+ z sqrt(p(1-p)/n + z^2/4n^2)) / (1 + z^2/n), p = k/n.
Interval wilson_interval(std::size_t k, std::size_t n, double z) {
  if (n == 0) return {};
  const double nn = static_cast<double>(n), p = static_cast<double>(k) / nn, z2 = z * z;
  const double centre = p + z2 / (2 * nn), half = z * std::sqrt(p * (1 - p) / nn + z2 / (4 * nn * nn));
  return {std::max(0.0, (centre - half) / (1 + z2 / nn)), std::min(1.0, (centre + half) / (1 + z2 / nn))};
}

namespace {

double stddev(const Eigen::VectorXd& v) {
  if (v.size() < 2) return 0;
  return std::sqrt((v.array() - v.mean()).square().sum() / static_cast<double>(v.size() - 1));
}

/// Ranks 1..n, ties at their mean rank.
std::vector<double> ranks(const std::vector<double>& x) {
  std::vector<std::size_t> idx(x.size());
  std::iota(idx.begin(), idx.end(), std::size_t{0});
  std::stable_sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return x[a] < x[b]; });
  std::vector<double> r(x.size());
  for (std::size_t i = 0; i < idx.size();) {
    std::size_t j = i;
    while (j + 1 < idx.size() && x[idx[j + 1]] == x[idx[i]]) ++j;
    const double mean_rank = 0.5 * static_cast<double>(i + j) + 1;
    for (std::size_t k = i; k <= j; ++k) r[idx[k]] = mean_rank;
    i = j + 1;
  }
  return r;
}

}  // namespace

// (T7.5) Least squares on centred columns (the intercept drops out), by column-pivoted QR so a
// constant (all-zero after centring) column gets b = 0 instead of breaking the solve.
Regression regress(const std::vector<double>& X, std::size_t d, const std::vector<double>& y) {
  Regression out;
  const std::size_t n = y.size();
  out.b.assign(d, 0.0);
  out.src.assign(d, 0.0);
  if (n < d + 2) return out;
  Eigen::MatrixXd A(n, d);
  Eigen::VectorXd Y(n);
  for (std::size_t i = 0; i < n; ++i) {
    Y(static_cast<Eigen::Index>(i)) = y[i];
    for (std::size_t j = 0; j < d; ++j) A(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = X[i * d + j];
  }
  out.ok = true;
  const double sy = stddev(Y);
  if (!(sy > 0)) {
    out.r2 = 1;
    return out;
  }
  A = A.rowwise() - A.colwise().mean();
  const Eigen::VectorXd Yc = Y.array() - Y.mean();
  const Eigen::VectorXd b = A.colPivHouseholderQr().solve(Yc);
  const Eigen::VectorXd res = Yc - A * b;
  out.r2 = 1 - res.squaredNorm() / Yc.squaredNorm();
  for (std::size_t j = 0; j < d; ++j) {
    const auto jj = static_cast<Eigen::Index>(j);
    out.b[j] = b(jj);
    out.src[j] = b(jj) * stddev(A.col(jj)) / sy;
  }
  return out;
}

double spearman(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() < 2 || x.size() != y.size()) return 0;
  const std::vector<double> rx = ranks(x), ry = ranks(y);
  const double m = 0.5 * static_cast<double>(x.size() + 1);
  double sxy = 0, sxx = 0, syy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxy += (rx[i] - m) * (ry[i] - m);
    sxx += (rx[i] - m) * (rx[i] - m);
    syy += (ry[i] - m) * (ry[i] - m);
  }
  return sxx > 0 && syy > 0 ? sxy / std::sqrt(sxx * syy) : 0;
}

}  // namespace vca::uncertainty
