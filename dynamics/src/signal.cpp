#include <vca/dynamics/signal.hpp>

#include <algorithm>
#include <cmath>

#include <vca/common/constants.hpp>

namespace vca::dynamics {

double interp_linear(const std::vector<double>& t, const std::vector<double>& v, double time) {
  if (t.empty()) return 0.0;
  if (time <= t.front()) return v.front();
  if (time >= t.back()) return v.back();
  const std::size_t i = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), time) - t.begin());
  const double w = (time - t[i - 1]) / (t[i] - t[i - 1]);
  return v[i - 1] + w * (v[i] - v[i - 1]);
}

// Chirp: phase 2 pi (f0 tau + (f1 - f0) tau^2 / (2 T)), tau = t - t_start, for 0 <= tau <= T;
// the instantaneous frequency runs linearly from f0 to f1, then stays at f1.
double Signal::operator()(double time) const {
  const double tau = time - t_start;
  switch (kind) {
    case SignalKind::Step: return tau >= 0 ? initial + amplitude : initial;
    case SignalKind::Ramp: {
      if (tau <= 0) return initial;
      const double r = initial + rate * tau;
      return rate >= 0 ? std::min(r, final) : std::max(r, final);
    }
    case SignalKind::Sine:
      return tau < 0 ? offset : offset + amplitude * std::sin(2 * common::constants::pi * f0 * tau);
    case SignalKind::Chirp: {
      if (tau < 0) return offset;
      double phase;
      if (tau <= t_chirp)
        phase = f0 * tau + (f1 - f0) * tau * tau / (2 * t_chirp);
      else
        phase = f0 * t_chirp + (f1 - f0) * t_chirp / 2 + f1 * (tau - t_chirp);
      return offset + amplitude * std::sin(2 * common::constants::pi * phase);
    }
    case SignalKind::Steps: {
      if (tau < 0) return initial;
      const double ph = std::fmod(tau, period);
      return ph < 0.5 * period ? initial + amplitude : initial;
    }
    case SignalKind::Piecewise: return interp_linear(t, v, time);
  }
  return 0.0;
}

double LoadForce::operator()(double time) const {
  return constant + (t.empty() ? 0.0 : interp_linear(t, F, time));
}

}  // namespace vca::dynamics
