#pragma once
// Unit conversion factors: the one place where non-SI units meet the code.
// Everything inside vca is SI (m, A, T, A/m, H/m, Wb, N, J, H, s, K, rad). Input parsing multiplies
// by these factors (r = r_mm * units::mm); output divides (x / units::mm). Never scale in place.
#include <numbers>

namespace vca::common::units {
inline constexpr double mm = 1e-3;          ///< millimetre [m]
inline constexpr double mm2 = 1e-6;         ///< square millimetre [m^2]
inline constexpr double mm3 = 1e-9;         ///< cubic millimetre [m^3]
inline constexpr double A_per_mm2 = 1e6;    ///< current density [A/m^2]
inline constexpr double kA_per_m = 1e3;     ///< magnetic field [A/m]
inline constexpr double mT = 1e-3;          ///< millitesla [T]
inline constexpr double mH = 1e-3;          ///< millihenry [H]
inline constexpr double gram = 1e-3;        ///< gram [kg]
inline constexpr double deg = std::numbers::pi / 180.0;  ///< degree [rad]
inline constexpr double celsius_offset = 273.15;         ///< T[K] = T[C] + 273.15
}  // namespace vca::common::units
