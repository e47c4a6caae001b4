#pragma once
// Axis ticks at 1-2-5 multiples of a power of ten, and their labels.
#include <string>
#include <vector>

namespace vca::raster {

struct TickSet {
  std::vector<double> values;  ///< ascending, inside [lo, hi]
  double step = 0;
  int decimals = 0;  ///< digits after the point the labels need
};

/// Ticks at multiples of a 1-2-5 step inside [lo, hi], about @p target intervals: the smallest
/// step >= (hi - lo) / target, then smaller ones until at least two ticks fall inside. Empty
/// unless hi > lo and target >= 1.
TickSet nice_ticks(double lo, double hi, int target);
/// The 1-2-5 multiple of a power of ten nearest to @p x > 0 (in log scale).
double nearest_125(double x);
/// Fixed-point text without "-0".
std::string format_fixed(double v, int decimals);
/// Label of tick @p v of @p ticks: format_fixed(v, ticks.decimals), or 3 significant digits
/// ("1.5e+06", "2e-06") when the ticks are >= 1e6 in magnitude or need more than 5 decimals.
std::string tick_label(double v, const TickSet& ticks);

}  // namespace vca::raster
