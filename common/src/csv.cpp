#include <vca/common/csv.hpp>

#include <vca/common/error.hpp>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

namespace vca::common {

int CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return static_cast<int>(i);
  return -1;
}

std::vector<double> CsvTable::values(const std::string& name, const std::string& source) const {
  const int c = column(name);
  if (c < 0) throw InputError(source, name, 1, "required column is missing");
  std::vector<double> v;
  v.reserve(rows.size());
  for (const auto& r : rows) v.push_back(r[static_cast<std::size_t>(c)]);
  return v;
}

namespace {
std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(trim(cell));
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}
}  // namespace

CsvTable read_csv(const std::filesystem::path& file, CsvNan nan) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) throw InputError(file.string(), "", 0, "is a directory, not a CSV file");
  std::ifstream in(file);
  if (!in) throw InputError(file.string(), "", 0, "cannot open file");
  return parse_csv(in, file.string(), nan);
}

CsvTable parse_csv(std::istream& in, const std::string& source, CsvNan nan) {
  const std::filesystem::path file(source);
  CsvTable t;
  std::string line;
  int lineno = 0;
  bool have_header = false;
  while (std::getline(in, line)) {
    ++lineno;
    if (lineno == 1 && line.size() >= 2 &&
        ((line[0] == '\xFF' && line[1] == '\xFE') || (line[0] == '\xFE' && line[1] == '\xFF')))
      throw InputError(file.string(), "", 1, "the file is UTF-16 encoded; save it as UTF-8 (or ASCII) text");
    if (line.find('\0') != std::string::npos)
      throw InputError(file.string(), "", lineno,
                       "the line holds NUL bytes: the file is UTF-16 or binary, not UTF-8 (or ASCII) text");
    // A UTF-8 byte-order mark (as some spreadsheets write) is not part of the first column's name.
    if (lineno == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);
    const std::string s = trim(line);
    if (s.empty() || s[0] == '#') continue;
    const auto cells = split(s);
    if (!have_header) {
      for (const auto& c : cells) {
        std::string name = c;
        if (name.size() >= 2 && name.front() == '"' && name.back() == '"')
          name = name.substr(1, name.size() - 2);
        t.columns.push_back(name);
      }
      have_header = true;
      continue;
    }
    if (cells.size() != t.columns.size())
      throw InputError(file.string(), "", lineno,
                       fmt::format("row has {} cells, header has {}", cells.size(), t.columns.size()));
    std::vector<double> row;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      char* end = nullptr;
      const double v = std::strtod(cells[i].c_str(), &end);
      if (cells[i].empty() || end == nullptr || *end != '\0' || std::isinf(v) ||
          (std::isnan(v) && nan == CsvNan::Reject))
        throw InputError(file.string(), t.columns[i], lineno,
                         fmt::format("'{}' is not a finite number", clip(cells[i])));
      row.push_back(v);
    }
    t.rows.push_back(std::move(row));
  }
  if (!have_header) throw InputError(file.string(), "", 0, "no header row");
  return t;
}

void write_csv(std::ostream& out, const CsvTable& table, int significant_digits) {
  for (std::size_t i = 0; i < table.columns.size(); ++i)
    out << (i ? "," : "") << table.columns[i];
  out << "\n";
  for (const auto& r : table.rows) {
    for (std::size_t i = 0; i < r.size(); ++i)
      out << (i ? "," : "") << fmt::format("{:.{}g}", r[i], significant_digits);
    out << "\n";
  }
}

}  // namespace vca::common
