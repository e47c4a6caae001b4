#include <vca/design/pareto_csv.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include <vca/common/csv.hpp>
#include <vca/common/error.hpp>
#include <vca/common/units.hpp>

namespace vca::design {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

[[noreturn]] void rows_error(const std::string& reason) { throw common::InputError("", "--rows", 0, reason); }

std::size_t parse_index(const std::string& text, const std::string& what) {
  const std::string t = trim(text);
  if (t.empty() || t.find_first_not_of("0123456789") != std::string::npos)
    rows_error(fmt::format("'{}' is not {} (a non-negative whole number)", t, what));
  if (t.size() > 15) rows_error(fmt::format("'{}' is too large for {}", t, what));
  return static_cast<std::size_t>(std::stoull(t));
}

}  // namespace

const std::vector<std::string>& pareto_csv_columns() {
  static const std::vector<std::string> cols = {
      "B_g_T", "J_A_per_mm2", "l_m_mm", "l_mm", "r_mm",   "g_mm",  "r_m_mm", "F_N",   "P_W",    "i_w_A",
      "V_V",   "R_ohm",       "violation", "Phi_Wb", "x1_mm", "x2_mm", "x3_mm", "R_A_mm", "L_A_mm", "selected"};
  return cols;
}

std::vector<ParetoCsvRow> read_pareto_csv(const std::filesystem::path& file) {
  const std::string src = file.string();
  std::ifstream in(file);
  if (!in) throw common::InputError(src, "", 0, "cannot open file (a pareto.csv written by `vca optimize`)");
  std::stringstream buf;
  buf << in.rdbuf();
  const std::string text = buf.str();

  // Line numbers of the header and of each data row (parse_csv skips blank and '#' lines).
  int header_line = 0;
  std::vector<int> row_lines;
  {
    std::istringstream ls(text);
    std::string line;
    int k = 0;
    while (std::getline(ls, line)) {
      ++k;
      const std::string t = trim(line);
      if (t.empty() || t[0] == '#') continue;
      if (header_line == 0)
        header_line = k;
      else
        row_lines.push_back(k);
    }
  }
  std::istringstream is(text);
  const common::CsvTable t = common::parse_csv(is, src);  // throws (file, column, line) for a bad number

  std::vector<int> col;
  for (const auto& c : pareto_csv_columns()) {
    const int i = t.column(c);
    if (i < 0)
      throw common::InputError(src, c, header_line,
                       "required column is missing from the header (is this a pareto.csv written by `vca optimize`?)");
    col.push_back(i);
  }
  constexpr double mm = common::units::mm;
  std::vector<ParetoCsvRow> rows;
  rows.reserve(t.rows.size());
  std::size_t n_selected = 0;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const auto& r = t.rows[i];
    ParetoCsvRow p;
    p.index = i;
    p.line = i < row_lines.size() ? row_lines[i] : 0;
    std::size_t k = 0;
    auto next = [&]() { return r[static_cast<std::size_t>(col[k++])]; };
    auto positive = [&](double scale) {
      const std::string& name = pareto_csv_columns()[k];
      const double v = next();
      if (!(v > 0)) throw common::InputError(src, name, p.line, fmt::format("must be positive (got {})", v));
      return v * scale;
    };
    p.B_g = positive(1.0);
    p.J = positive(common::units::A_per_mm2);
    p.l_m = positive(mm);
    p.l = positive(mm);
    p.r = positive(mm);
    p.g = positive(mm);
    p.r_m = positive(mm);
    p.F = next();
    p.P = next();
    p.i_w = next();
    p.V = next();
    p.R = next();
    p.violation = next();
    p.Phi = next();
    p.x1 = next() * mm;
    p.x2 = next() * mm;
    p.x3 = next() * mm;
    p.R_A = next() * mm;
    p.L_A = next() * mm;
    const double sel = next();
    if (sel != 0 && sel != 1) throw common::InputError(src, "selected", p.line, fmt::format("must be 0 or 1 (got {})", sel));
    p.selected = sel == 1;
    if (p.selected && ++n_selected > 1)
      throw common::InputError(src, "selected", p.line, "a second row is marked selected (exactly one or none may be)");
    rows.push_back(p);
  }
  return rows;
}

std::size_t selected_row(const std::vector<ParetoCsvRow>& rows) {
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (rows[i].selected) return i;
  return rows.size();
}

// spread:K by farthest-point (maximin) sampling in the normalised objective space: each of r, g,
// r_m scaled by its range over the rows (a constant objective is left out), so r (which spans
// metres near g = c) does not swamp g. Seeds, in this order while fewer than K: the selected row,
// the first and the last row (the front's ends, smallest and largest g); then, repeatedly, the
// row farthest from all chosen ones (ties: lower index). Arc length along the file's order is not
// used: the NSGA-II front is a noisy 3-D set whose rows, sorted by g, zigzag in r and r_m (520
// reversals of r in the paper's 918 rows; the polyline is 5x longer than the front), so arc
// length crowds the samples where the noise is. Maximin covers the front evenly whatever the
// noise: every row lies within the smallest distance between the designs chosen after the seeds.
std::vector<std::size_t> select_rows(const std::string& spec_in, std::size_t n, std::size_t selected,
                                     const std::vector<double>& objectives) {
  const std::string spec = trim(spec_in);
  std::vector<std::size_t> out;
  if (spec.empty()) rows_error("empty: give all, selected, indices such as 3,17,42, or spread:K");
  if (spec == "all") {
    for (std::size_t i = 0; i < n; ++i) out.push_back(i);
    return out;
  }
  if (spec == "selected") {
    if (selected >= n) rows_error(n == 0 ? "the table has no rows" : "no row of the table is marked selected");
    return {selected};
  }
  if (spec.rfind("spread:", 0) == 0) {
    const std::size_t K = parse_index(spec.substr(7), "the number of designs K of spread:K");
    if (K == 0) rows_error("spread:K needs K >= 1");
    if (K >= n) {
      for (std::size_t i = 0; i < n; ++i) out.push_back(i);
      return out;
    }
    if (!objectives.empty() && objectives.size() != 3 * n)
      throw std::invalid_argument("select_rows: objectives must hold 3 values per row");
    std::vector<double> u;  // normalised coordinates, 3 per row (or the index when none)
    std::size_t dim = 1;
    if (objectives.empty()) {
      for (std::size_t i = 0; i < n; ++i) u.push_back(static_cast<double>(i));
    } else {
      dim = 3;
      u.assign(3 * n, 0.0);
      for (std::size_t k = 0; k < 3; ++k) {
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        for (std::size_t i = 0; i < n; ++i) {
          lo = std::min(lo, objectives[3 * i + k]);
          hi = std::max(hi, objectives[3 * i + k]);
        }
        if (hi > lo)
          for (std::size_t i = 0; i < n; ++i) u[3 * i + k] = (objectives[3 * i + k] - lo) / (hi - lo);
      }
    }
    auto dist2 = [&](std::size_t i, std::size_t j) {
      double d2 = 0;
      for (std::size_t k = 0; k < dim; ++k) {
        const double d = u[dim * i + k] - u[dim * j + k];
        d2 += d * d;
      }
      return d2;
    };
    std::vector<bool> taken(n, false);
    std::vector<double> near(n, std::numeric_limits<double>::infinity());  // squared distance to the chosen
    auto take = [&](std::size_t c) {
      taken[c] = true;
      out.push_back(c);
      for (std::size_t i = 0; i < n; ++i) near[i] = std::min(near[i], dist2(i, c));
    };
    for (std::size_t c : {selected, std::size_t{0}, n - 1})
      if (out.size() < K && c < n && !taken[c]) take(c);
    while (out.size() < K) {
      std::size_t best = n;
      for (std::size_t i = 0; i < n; ++i)
        if (!taken[i] && (best == n || near[i] > near[best])) best = i;
      take(best);
    }
    std::sort(out.begin(), out.end());
    return out;
  }
  // A list of indices.
  std::set<std::size_t> seen;
  std::stringstream ss(spec);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const std::size_t i = parse_index(item, "a row index (give all, selected, spread:K or indices such as 3,17,42)");
    if (i >= n) rows_error(fmt::format("row {} does not exist (the table has {} rows, numbered 0 to {})", i, n,
                                       n == 0 ? 0 : n - 1));
    if (!seen.insert(i).second) rows_error(fmt::format("row {} is given twice", i));
  }
  if (!spec.empty() && spec.back() == ',') rows_error("trailing comma: expected a row index after it");
  out.assign(seen.begin(), seen.end());
  return out;
}

std::vector<std::size_t> select_rows(const std::string& spec, const std::vector<ParetoCsvRow>& rows) {
  std::vector<double> f;
  f.reserve(3 * rows.size());
  for (const auto& r : rows) f.insert(f.end(), {r.r, r.g, r.r_m});
  return select_rows(spec, rows.size(), selected_row(rows), f);
}

}  // namespace vca::design
