#pragma once
// Step-response figures of a sampled trajectory (linear interpolation between samples).
//   rise time      t(10 %) -> t(90 %) of the change from the initial to the final value
//   overshoot      max excursion beyond the final value, % of the change
//   settling time  last time |y - y_final| > 2 % of the change, from the step instant
//   final value    the last sample; steady-state error = reference - final value
#include <optional>
#include <vector>

namespace vca::dynamics {

struct StepMetrics {
  std::optional<double> rise_time, overshoot_pct, settling_time;  ///< [s], [%], [s]
  double final_value = 0;
  double steady_state_error = 0;
};

/// @param t sample times, @param y values, @param t_step the step instant,
/// @param y_initial value before the step, @param reference final reference value.
StepMetrics step_metrics(const std::vector<double>& t, const std::vector<double>& y, double t_step,
                         double y_initial, double reference);

}  // namespace vca::dynamics
