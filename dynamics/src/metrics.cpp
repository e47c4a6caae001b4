#include <vca/dynamics/metrics.hpp>

#include <algorithm>
#include <cmath>

namespace vca::dynamics {

StepMetrics step_metrics(const std::vector<double>& t, const std::vector<double>& y, double t_step,
                         double y_initial, double reference) {
  StepMetrics m;
  if (t.empty() || t.size() != y.size()) return m;
  m.final_value = y.back();
  m.steady_state_error = reference - m.final_value;
  const double delta = m.final_value - y_initial;
  if (delta == 0) return m;
  const double sgn = delta > 0 ? 1.0 : -1.0;
  // First upward crossing (in the direction of the step) of level, interpolated.
  auto first_crossing = [&](double level) -> std::optional<double> {
    for (std::size_t i = 1; i < t.size(); ++i) {
      if (t[i] < t_step) continue;
      const double a = sgn * (y[i - 1] - level), b = sgn * (y[i] - level);
      if (a < 0 && b >= 0) return t[i - 1] + (t[i] - t[i - 1]) * (-a) / (b - a);
      if (a >= 0 && t[i - 1] >= t_step && i == 1) return t[i - 1];
    }
    return std::nullopt;
  };
  const auto t10 = first_crossing(y_initial + 0.1 * delta);
  const auto t90 = first_crossing(y_initial + 0.9 * delta);
  if (t10 && t90) m.rise_time = *t90 - *t10;
  double peak = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= t_step) peak = std::max(peak, sgn * (y[i] - m.final_value));
  m.overshoot_pct = 100.0 * peak / std::abs(delta);
  const double band = 0.02 * std::abs(delta);
  double t_last = t_step;
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (t[i] < t_step) continue;
    const double a = std::abs(y[i - 1] - m.final_value) - band, b = std::abs(y[i] - m.final_value) - band;
    if (a > 0 && b <= 0)  // leaves the band region: interpolate the entry time
      t_last = t[i - 1] + (t[i] - t[i - 1]) * a / (a - b);
    else if (b > 0)
      t_last = t[i];
  }
  m.settling_time = t_last - t_step;
  return m;
}

}  // namespace vca::dynamics
