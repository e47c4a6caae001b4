#pragma once
// The actuator's position-dependent characteristics from FEA (paper Table 4: K(x) Fig. 16,
// L(x) Fig. 9): the CSV that `vca sweep` writes, or any CSV with the same columns:
//   x_mm, K_N_per_A, and L_inc_mH and/or L_app_mH (other columns are ignored).
// Stored in SI and interpolated with PCHIP (pchip.hpp, docs/theory.md (T6.1)).
// Or the flux-linkage and force maps psi(x, i), F(x, i) of a sweep over currents (maps.csv,
// flux_map.hpp, (T6.25)): then `map` is set and drives the model; K and L hold its small-signal
// curves dF/di and L_inc at i = 0 (for sim.csv, sim.json and the amplifier's bandwidth).
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <vca/dynamics/flux_map.hpp>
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
  /// The current at which K = F/I was computed [A] (the table's I_A column), if known. K then
  /// already holds the reluctance force (I0/2) L'(x): the energy-consistent model takes
  /// k_B = K - (I0/2) L' (T6.7). Unknown (a table without I_A): K is taken as k_B (I0 = 0).
  std::optional<double> I0;
  /// The psi(x, i), F(x, i) map, when the table is one (read_actuator_tables of a maps.csv).
  std::shared_ptr<const FluxMap> map;

  /// Build the interpolants; throws InputError (naming @p source) on invalid data.
  static ActuatorTables from_columns(std::string source, std::vector<double> x_m,
                                     std::vector<double> K_N_per_A, std::vector<double> L_H,
                                     std::string L_column = "L_H");
  /// A table with constant K and L over [x0, x1] (tests, and quick studies without FEA).
  static ActuatorTables constant(double K_N_per_A, double L_H, double x0, double x1);
  /// Tables driven by @p map; K(x) = dF/di and L(x) = L_inc at i = 0 on the map's positions.
  static ActuatorTables from_map(std::shared_ptr<const FluxMap> map);
  double x_lo() const { return x.front(); }
  double x_hi() const { return x.back(); }
};

/// Read and validate a table CSV (vca::read_csv): x strictly increasing, K finite, L > 0, at
/// least 2 rows, one current (I_A, if there, the same on every row: a multi-current table.csv is
/// refused with a pointer to table_I<k>.csv and maps.csv). Errors name the file, the column and
/// the line.
ActuatorTables read_tables(const std::filesystem::path& file,
                           InductanceKind kind = InductanceKind::Auto);

/// A maps.csv (recognised by its columns, is_flux_map_csv) as a map, anything else by read_tables.
ActuatorTables read_actuator_tables(const std::filesystem::path& file,
                                    InductanceKind kind = InductanceKind::Auto);

}  // namespace vca::dynamics
