#pragma once
// CSV tables as MATLAB's readtable and Simulink lookup blocks read them: a header row of column
// names (each with its unit, e.g. x_mm, F_N), then numeric rows, comma-separated, '#' comments
// allowed before the header when reading.
#include <filesystem>
#include <istream>
#include <ostream>
#include <string>
#include <vector>

namespace vca::common {

struct CsvTable {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  /// Index of a column, or -1.
  int column(const std::string& name) const;
  /// The values of one column; throws InputError naming @p source if missing.
  std::vector<double> values(const std::string& name, const std::string& source) const;
};

/// Whether a cell may read NaN ("nan", "NaN", as write_csv writes a value that is not defined,
/// e.g. a failed sweep row): tables written by vca allow it, input data (B-H curves, measured
/// data) do not. Infinities are never accepted.
enum class CsvNan { Reject, Allow };

/// Read a numeric CSV; throws InputError (file, line) on malformed content.
CsvTable read_csv(const std::filesystem::path& file, CsvNan nan = CsvNan::Reject);
/// The same from a stream; @p source names it in error messages.
CsvTable parse_csv(std::istream& in, const std::string& source, CsvNan nan = CsvNan::Reject);

/// Write @p table with full double precision (%.17g is not needed for reports; 10 significant
/// digits keep 1e-10 relative, far below every tolerance).
void write_csv(std::ostream& out, const CsvTable& table, int significant_digits = 10);

}  // namespace vca::common
