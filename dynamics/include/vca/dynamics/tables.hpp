#pragma once
// The actuator's position-dependent characteristics from FEA (paper Table 4: K(x) Fig. 16,
// L(x) Fig. 9): the CSV that `vca sweep` writes, or any CSV with the same columns:
//   x_mm, K_N_per_A, and L_inc_mH and/or L_app_mH (other columns are ignored).
// Stored in SI and interpolated with PCHIP (pchip.hpp, docs/theory.md (T6.1)).
#include <filesystem>
#include <string>
#include <vector>

#include <vca/dynamics/pchip.hpp>

namespace vca::dynamics {

/// Which inductance column of the table drives the coil equation (22).
enum class InductanceKind {
  Auto,         ///< L_inc_mH if present, else L_app_mH
  Incremental,  ///< L_inc_mH: dpsi/dI at the operating point (the small-signal inductance)
  Apparent,     ///< L_app_mH: psi/I
};

struct ActuatorTables {
  std::string source;       ///< file name (for messages)
  std::vector<double> x;    ///< positions [m], strictly increasing
  std::vector<double> K;    ///< force constant [N/A]
  std::vector<double> L;    ///< inductance [H], > 0
  std::string L_column;     ///< which column L came from
  Pchip K_of_x, L_of_x;

  /// Build the interpolants; throws InputError (naming @p source) on invalid data.
  static ActuatorTables from_columns(std::string source, std::vector<double> x_m,
                                     std::vector<double> K_N_per_A, std::vector<double> L_H,
                                     std::string L_column = "L_H");
  /// A table with constant K and L over [x0, x1] (tests, and quick studies without FEA).
  static ActuatorTables constant(double K_N_per_A, double L_H, double x0, double x1);
  double x_lo() const { return x.front(); }
  double x_hi() const { return x.back(); }
};

/// Read and validate a table CSV (vca::read_csv): x strictly increasing, K finite, L > 0, at
/// least 2 rows. Errors name the file, the column and the line.
ActuatorTables read_tables(const std::filesystem::path& file,
                           InductanceKind kind = InductanceKind::Auto);

}  // namespace vca::dynamics
