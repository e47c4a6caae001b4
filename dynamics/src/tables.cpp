#include <vca/dynamics/tables.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstdio>

#include <fmt/format.h>

#include <vca/common/csv.hpp>
#include <vca/common/error.hpp>
#include <vca/common/log.hpp>
#include <vca/common/units.hpp>

namespace vca::dynamics {

ActuatorTables ActuatorTables::from_columns(std::string source, std::vector<double> x_m,
                                            std::vector<double> K_N_per_A, std::vector<double> L_H,
                                            std::string L_column) {
  ActuatorTables t;
  t.source = std::move(source);
  if (x_m.size() < 2)
    throw common::InputError(t.source, "x_mm", 0, fmt::format("need at least 2 rows, got {}", x_m.size()));
  // Data rows start on line 2 when the file has no comment lines; read_tables passes exact lines.
  t.x = std::move(x_m);
  t.K = std::move(K_N_per_A);
  t.L = std::move(L_H);
  t.L_column = std::move(L_column);
  t.K_of_x = Pchip(t.x, t.K);
  t.L_of_x = Pchip(t.x, t.L);
  return t;
}

ActuatorTables ActuatorTables::from_map(std::shared_ptr<const FluxMap> map) {
  std::vector<double> K, L;
  for (double x : map->x()) {
    const MapPoint m = map->at(x, 0.0);
    K.push_back(m.Wxi);
    L.push_back(m.Wii);
  }
  ActuatorTables t = from_columns(map->source(), map->x(), std::move(K), std::move(L), "map: L_inc at i = 0");
  t.map = std::move(map);
  return t;
}

ActuatorTables ActuatorTables::constant(double K_N_per_A, double L_H, double x0, double x1) {
  return from_columns("(constant K, L)", {x0, x1}, {K_N_per_A, K_N_per_A}, {L_H, L_H}, "L_H");
}

namespace {
// Line number of data row i in the file (read_csv drops comments and blank lines, so count).
std::vector<int> data_lines(const std::filesystem::path& file) {
  std::vector<int> lines;
  std::FILE* f = std::fopen(file.string().c_str(), "r");
  if (f == nullptr) return lines;
  char buf[4096];
  int lineno = 0;
  bool header = false;
  while (std::fgets(buf, sizeof buf, f) != nullptr) {
    ++lineno;
    std::string s(buf);
    const auto b = s.find_first_not_of(" \t\r\n");
    if (b == std::string::npos || s[b] == '#') continue;
    if (!header) {
      header = true;
      continue;
    }
    lines.push_back(lineno);
  }
  std::fclose(f);
  return lines;
}
}  // namespace

ActuatorTables read_tables(const std::filesystem::path& file, InductanceKind kind) {
  const std::string src = file.string();
  // A sweep's table marks a failed position (status != 0) with NaN values, and a value that is
  // not defined (F_stress_N where no air surrounds the coil) is NaN too: read them, and skip the
  // rows whose x, K or L is NaN (issue 13.3).
  const common::CsvTable csv = common::read_csv(file, common::CsvNan::Allow);
  const std::vector<int> lines = data_lines(file);
  auto line_of = [&](std::size_t i) { return i < lines.size() ? lines[i] : 0; };

  std::string L_col;
  switch (kind) {
    case InductanceKind::Incremental: L_col = "L_inc_mH"; break;
    case InductanceKind::Apparent: L_col = "L_app_mH"; break;
    case InductanceKind::Auto:
      if (csv.column("L_inc_mH") >= 0)
        L_col = "L_inc_mH";
      else if (csv.column("L_app_mH") >= 0)
        L_col = "L_app_mH";
      else
        throw common::InputError(src, "L_inc_mH", 1,
                         "required column is missing (need L_inc_mH or L_app_mH)");
      break;
  }
  const auto x_mm = csv.values("x_mm", src);
  std::optional<double> I0;
  if (csv.column("I_A") >= 0) {
    const auto I = csv.values("I_A", src);
    std::vector<double> distinct;
    for (double i : I)
      if (std::find(distinct.begin(), distinct.end(), i) == distinct.end()) distinct.push_back(i);
    if (distinct.size() > 1) {
      std::string list;
      for (std::size_t k = 0; k < distinct.size(); ++k)
        list += fmt::format("{}{} A (table_I{}.csv)", k ? ", " : "", distinct[k], k + 1);
      throw common::InputError(
          src, "I_A", line_of(0),
          fmt::format("the table holds {} currents ({}): a K(x)/L(x) table has one current. Pass one of "
                      "the sweep's one-current tables table_I<k>.csv (k in the order of sweep.json's "
                      "currents_A) or, for the model on all currents, its maps.csv",
                      distinct.size(), list));
    }
    if (!I.empty()) I0 = I.front();
  }
  const auto K_all = csv.values("K_N_per_A", src);
  const auto L_mH = csv.values(L_col, src);
  std::vector<double> x, K, L;
  std::size_t skipped = 0;
  double x_last = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < x_mm.size(); ++i) {
    if (std::isnan(x_mm[i]))
      throw common::InputError(src, "x_mm", line_of(i), "x is NaN: every row needs its position");
    if (!(x_mm[i] > x_last))
      throw common::InputError(src, "x_mm", line_of(i),
                       fmt::format("x must be strictly increasing ({} mm after {} mm)", x_mm[i], x_last));
    x_last = x_mm[i];
    if (std::isnan(K_all[i]) || std::isnan(L_mH[i])) {
      common::log::warn("{}:{}: K or {} is NaN at x = {} mm (a failed sweep position): row skipped", src, line_of(i),
                        L_col, x_mm[i]);
      ++skipped;
      continue;
    }
    if (!(L_mH[i] > 0))
      throw common::InputError(src, L_col, line_of(i),
                       fmt::format("inductance must be positive (got {} mH)", L_mH[i]));
    x.push_back(x_mm[i] * common::units::mm);
    K.push_back(K_all[i]);
    L.push_back(L_mH[i] * common::units::mH);
  }
  if (x.size() < 2)
    throw common::InputError(src, "x_mm", line_of(0),
                             fmt::format("need at least 2 data rows with finite K and {}, got {}{}", L_col, x.size(),
                                         skipped ? fmt::format(" ({} skipped: NaN)", skipped) : std::string()));
  ActuatorTables t = ActuatorTables::from_columns(src, std::move(x), std::move(K), std::move(L), L_col);
  t.I0 = I0;
  return t;
}

ActuatorTables read_actuator_tables(const std::filesystem::path& file, InductanceKind kind) {
  if (is_flux_map_csv(file)) return ActuatorTables::from_map(std::make_shared<const FluxMap>(read_flux_map(file)));
  return read_tables(file, kind);
}

}  // namespace vca::dynamics
