#pragma once
// Portable random numbers for the optimiser. std::mt19937_64 is specified bit for bit by the C++
// standard, but std::uniform_real_distribution & co. are not (libstdc++ and libc++ differ), so the
// distributions are written here: a seed gives the same sequence on every conforming library.
#include <cstdint>
#include <random>

namespace vca::design {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}

  /// Uniform on [0, 1): the top 53 bits of one 64-bit draw, times 2^-53 (exactly representable).
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  /// Uniform on [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Uniform integer in [0, n), n > 0, unbiased (rejection of the incomplete last block).
  std::uint64_t below(std::uint64_t n) {
    const std::uint64_t limit = UINT64_MAX - UINT64_MAX % n;
    std::uint64_t x;
    do x = engine_(); while (x >= limit);
    return x % n;
  }
  bool coin() { return (engine_() >> 63) != 0; }

 private:
  std::mt19937_64 engine_;
};

}  // namespace vca::design
