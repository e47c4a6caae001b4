#pragma once
// Input signals of the time-domain model: the position reference r(t) [m] in closed loop, or the
// command voltage V(t) [V] in open loop, and the load force F_E(t) [N]. Values in SI.
#include <string>
#include <vector>

namespace vca::dynamics {

enum class SignalKind { Step, Ramp, Sine, Chirp, Steps, Piecewise };

struct Signal {
  SignalKind kind = SignalKind::Step;
  double initial = 0;     ///< value before t_start (Step, Ramp), or the low level (Steps)
  double amplitude = 0;   ///< step height, sine/chirp amplitude, Steps: high - low
  double offset = 0;      ///< sine/chirp mean value
  double t_start = 0;     ///< [s]
  double rate = 0;        ///< Ramp slope [unit/s]
  double final = 0;       ///< Ramp end value (the ramp holds there)
  double f0 = 1, f1 = 10; ///< Sine frequency (f0) / chirp start and end frequencies [Hz]
  double t_chirp = 1;     ///< chirp sweep duration [s] (linear frequency sweep f0 -> f1)
  double period = 2;      ///< Steps: period [s] (high for the first half, low for the second)
  std::vector<double> t, v;  ///< Piecewise: breakpoints [s] and values (linear in between,
                             ///< held outside)
  /// Value at time @p time.
  double operator()(double time) const;
  /// True if the signal changes only at isolated instants (Step, Steps): metrics apply.
  bool is_step() const { return kind == SignalKind::Step; }
};

/// A constant plus an optional piecewise-linear table (t [s], F [N]).
struct LoadForce {
  double constant = 0;
  std::vector<double> t, F;
  double operator()(double time) const;
  bool time_varying() const { return !t.empty(); }
};

/// Linear interpolation in a table (held outside), used by Piecewise and LoadForce.
double interp_linear(const std::vector<double>& t, const std::vector<double>& v, double time);

}  // namespace vca::dynamics
