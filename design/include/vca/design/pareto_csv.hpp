#pragma once
// Reading back the pareto.csv that `vca optimize` writes (docs/case-format.md, "[design]"), and
// choosing rows of it (`vca verify --rows`).
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include <vca/design/circuit.hpp>

namespace vca::design {

/// One row of pareto.csv, in SI units.
struct ParetoCsvRow {
  std::size_t index = 0;   ///< 0-based row index (the order of the file)
  int line = 0;            ///< 1-based line in the file
  double B_g = 0;          ///< [T]
  double J = 0;            ///< [A/m^2]
  double l_m = 0, l = 0, r = 0, g = 0, r_m = 0;  ///< [m]
  double F = 0, P = 0, i_w = 0, V = 0, R = 0;    ///< [N, W, A, V, ohm]
  double violation = 0;
  double Phi = 0;          ///< [Wb]
  double x1 = 0, x2 = 0, x3 = 0, R_A = 0, L_A = 0;  ///< stator as optimize sized it (exact) [m]
  bool selected = false;
  /// The design variables as a geometry (r, g, r_m, l_m, l, J), the input of candidate_geometry.
  CircuitGeometry geometry() const { return {r, g, r_m, l_m, l, J}; }
};

/// The columns read_pareto_csv requires (others, e.g. g6_P_minus_P_max_W, are allowed and ignored).
const std::vector<std::string>& pareto_csv_columns();

/// Read @p file. Throws InputError (file, column, line) for a missing file, a missing column, a
/// cell that is not a finite number, a non-positive length or J, or `selected` not 0 / 1; and
/// (file, "selected", line) if more than one row is selected. An empty table is allowed.
std::vector<ParetoCsvRow> read_pareto_csv(const std::filesystem::path& file);

/// Index of the selected row of @p rows, or rows.size() if none is marked.
std::size_t selected_row(const std::vector<ParetoCsvRow>& rows);

/// Rows chosen by a `--rows` @p spec among @p n rows (0-based, sorted, no duplicates):
///  - `all`: 0..n-1;
///  - `selected`: {selected} (error if selected >= n: none marked);
///  - `3,17,42`: those indices (error for a non-number, an index >= n or a duplicate);
///  - `spread:K`: K rows covering the front evenly: farthest-point (maximin) sampling in the
///    normalised objective space (r, g, r_m), seeded with @p selected (when < n) and the first
///    and last rows (the front's ends); K >= n gives all. @p objectives: row-major (r, g, r_m),
///    3 n values; empty: by index instead. (Not arc length along the rows: the NSGA-II front
///    zigzags, see pareto_csv.cpp.)
/// Throws InputError("", "--rows", 0, reason).
std::vector<std::size_t> select_rows(const std::string& spec, std::size_t n, std::size_t selected,
                                     const std::vector<double>& objectives = {});

/// The same for rows read from pareto.csv (objectives r, g, r_m from the rows).
std::vector<std::size_t> select_rows(const std::string& spec, const std::vector<ParetoCsvRow>& rows);

}  // namespace vca::design
