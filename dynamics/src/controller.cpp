#include <vca/dynamics/controller.hpp>

#include <algorithm>
#include <cmath>

#include <vca/common/constants.hpp>

namespace vca::dynamics {

double quantize(double value, int bits, double lo, double hi) {
  if (bits <= 0) return value;
  const double levels = std::ldexp(1.0, bits) - 1.0;
  const double lsb = (hi - lo) / levels;
  const double k = std::clamp(std::round((value - lo) / lsb), 0.0, levels);
  return lo + k * lsb;
}

double GaussianNoise::next() {
  if (have_) {
    have_ = false;
    return spare_;
  }
  // u1 in (0, 1], u2 in [0, 1) from 53-bit mantissas.
  const double u1 = (static_cast<double>(gen_() >> 11) + 1.0) * 0x1.0p-53;
  const double u2 = static_cast<double>(gen_() >> 11) * 0x1.0p-53;
  const double r = std::sqrt(-2.0 * std::log(u1));
  spare_ = r * std::sin(2 * common::constants::pi * u2);
  have_ = true;
  return r * std::cos(2 * common::constants::pi * u2);
}

}  // namespace vca::dynamics
