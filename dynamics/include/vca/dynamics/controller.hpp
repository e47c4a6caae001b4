#pragma once
// Digital lead controller and the STM32 set-up's converters, paper sections 3.3 and 5.5.
//                                                          docs/theory.md (T6.17)-(T6.19)
//   C(z) = K_c (z - z_0)/(z - p_0)  <=>  u_k = p_0 u_{k-1} + K_c (e_k - z_0 e_{k-1})
//   e_k = r_k - y_k in millimetres; the command V_k = sat(DAC(u_k)) is held for [t_k, t_k+1).
// The filter state is the unsaturated u (a lead has no integrator to wind up; the saturated and
// unsaturated variants agree while |u| <= u_max, which is the linear regime).
#include <cstdint>
#include <random>

#include <vca/dynamics/params.hpp>

namespace vca::dynamics {

class LeadController {
 public:
  explicit LeadController(const ControllerParams& p) : p_(p) {}
  /// @param e_mm position error [mm]; returns the unsaturated output u_k [V].
  double update(double e_mm) {
    const double u = p_.pole * u_prev_ + p_.gain * (e_mm - p_.zero * e_prev_);
    u_prev_ = u;
    e_prev_ = e_mm;
    return u;
  }

 private:
  const ControllerParams& p_;
  double u_prev_ = 0, e_prev_ = 0;
};

/// Uniform mid-tread quantiser of @p bits over [lo, hi] (levels lo + k (hi - lo)/(2^bits - 1)),
/// clamped to the range. bits = 0: identity.
double quantize(double value, int bits, double lo, double hi);

/// Standard normal numbers from mt19937_64 by the Box-Muller transform, written out here so the
/// sequence is the same on every standard library (std::normal_distribution is not specified).
class GaussianNoise {
 public:
  explicit GaussianNoise(std::uint64_t seed) : gen_(seed) {}
  double next();

 private:
  std::mt19937_64 gen_;
  bool have_ = false;
  double spare_ = 0;
};

}  // namespace vca::dynamics
