#pragma once
// Physical constants, each defined once (anti-pattern 5 of STYLE.md: no duplicated macros).
#include <numbers>

namespace vca::common::constants {
/// Vacuum permeability [H/m]. The classical 4*pi*1e-7 is used throughout, as the paper does
/// (section 2.1); the 2019 SI value differs by 5.5e-10 relative, far below every tolerance here.
inline constexpr double mu0 = 4.0e-7 * std::numbers::pi;
inline constexpr double nu0 = 1.0 / mu0;  ///< vacuum reluctivity [m/H]
inline constexpr double pi = std::numbers::pi;
inline constexpr double g_n = 9.80665;    ///< standard gravity [m/s^2] (thermal model, eq. 30)
}  // namespace vca::common::constants
