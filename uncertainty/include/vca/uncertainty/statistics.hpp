#pragma once
// Sample statistics of a tolerance study (docs/theory.md T7.3-T7.5): quantiles, the yield's
// confidence interval, standardized regression coefficients and rank correlations.
#include <cstddef>
#include <vector>

namespace vca::uncertainty {

/// Quantile @p q in [0, 1] of @p values (Hyndman-Fan type 7, R's and NumPy's default: linear
/// between order statistics x_(floor h), x_(ceil h), h = (n - 1) q) (T7.3). NaN if empty.
double quantile(std::vector<double> values, double q);

/// Wilson's 95 % score interval of a proportion k / n (T7.4): {lo, hi}; {0, 1} for n = 0.
struct Interval {
  double lo = 0, hi = 1;
};
Interval wilson_interval(std::size_t k, std::size_t n, double z = 1.959963984540054);

/// Linear regression of y on the columns of X (n rows, d columns, row-major) with intercept
/// (T7.5): y ~ b0 + sum_j b_j x_j by least squares (QR). Standardized regression coefficients
/// SRC_j = b_j s(x_j) / s(y) and R^2. With uncorrelated inputs (LHS), SRC_j^2 is the share of
/// var(y) explained by x_j and sum SRC_j^2 = R^2 for a linear response.
struct Regression {
  std::vector<double> b;    ///< b_j per unit of x_j (no intercept)
  std::vector<double> src;  ///< SRC_j (0 for a constant column; all 0 if y is constant)
  double r2 = 0;            ///< coefficient of determination (1 if y is constant)
  bool ok = false;          ///< false: fewer than d + 2 rows
};
Regression regress(const std::vector<double>& X, std::size_t d, const std::vector<double>& y);

/// Spearman's rank correlation of x and y (Pearson's r of the ranks, ties at their mean rank)
/// (T7.5). 0 if either is constant or n < 2.
double spearman(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace vca::uncertainty
