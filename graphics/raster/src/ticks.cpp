#include <vca/raster/ticks.hpp>

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace vca::raster {

// Step: the smallest 1-2-5 multiple of a power of ten >= (hi - lo) / target, then smaller
// ones until at least two ticks fall inside [lo, hi].
TickSet nice_ticks(double lo, double hi, int target) {
  TickSet t;
  if (!(hi > lo) || target < 1 || !std::isfinite(hi - lo)) return t;
  const double raw = (hi - lo) / target;
  double mag = std::pow(10.0, std::floor(std::log10(raw)));
  std::vector<double> steps;
  for (int e = 1; e >= -2; --e)
    for (double m : {10.0, 5.0, 2.0, 1.0}) steps.push_back(m * mag * std::pow(10.0, e));
  std::size_t i = 0;
  while (i + 1 < steps.size() && steps[i + 1] >= raw * (1 - 1e-9)) ++i;
  for (; i < steps.size(); ++i) {
    const double step = steps[i];
    const double eps = 1e-9 * step;
    t.values.clear();
    for (double k = std::ceil((lo - eps) / step); k * step <= hi + eps; k += 1) t.values.push_back(k == 0 ? 0.0 : k * step);
    t.step = step;
    t.decimals = std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
    if (t.values.size() >= 2) break;
  }
  return t;
}

double nearest_125(double x) {
  const double e = std::floor(std::log10(x));
  const double mag = std::pow(10.0, e);
  double best = mag, best_d = 1e300;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    const double d = std::abs(std::log(x / (m * mag)));
    if (d < best_d) best = m * mag, best_d = d;
  }
  return best;
}

std::string format_fixed(double v, int decimals) {
  std::string s = fmt::format("{:.{}f}", v, decimals);
  if (s.find_first_not_of("-0.") == std::string::npos && s[0] == '-') s.erase(0, 1);
  return s;
}

std::string tick_label(double v, const TickSet& ticks) {
  double big = 0;
  for (double t : ticks.values) big = std::max(big, std::abs(t));
  if (big >= 1e6 || ticks.decimals > 5) return v == 0 ? std::string("0") : fmt::format("{:.3g}", v);
  return format_fixed(v, ticks.decimals);
}

}  // namespace vca::raster
