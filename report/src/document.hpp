#pragma once
// The run directory as the report sees it: which outputs exist (each looked for in its stage
// folder and in the directory itself), their JSON parsed (null when missing or unreadable),
// and the embedded figures. Private to vca_report.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <vca/common/csv.hpp>

namespace vca::report {

class Document {
 public:
  explicit Document(std::filesystem::path dir);

  /// Relative path of @p file in the first of @p folders (each "" or "stage/") where it exists;
  /// "" if in none. Recorded in found().
  std::string locate(const std::vector<std::string>& folders, const std::string& file);
  /// Parsed JSON of a relative path ("" or unreadable: null).
  nlohmann::json load_json(const std::string& rel);
  /// table.csv and the like ("" or unreadable: nullopt).
  std::optional<common::CsvTable> load_csv(const std::string& rel);
  bool exists(const std::string& rel) const;

  /// <figure> with the PNG at @p rel embedded as a data URI, width/height attributes set to its
  /// pixel size (data-src names the file); "" if it does not exist.
  std::string figure(const std::string& rel, const std::string& caption, const std::string& css_class = "");

  const std::filesystem::path& dir() const { return dir_; }
  const std::vector<std::string>& found() const { return found_; }
  const std::vector<std::string>& images() const { return images_; }
  /// Problems met while reading (an unreadable JSON file): listed in the provenance section.
  const std::vector<std::string>& notes() const { return notes_; }

  // The outputs of a run, located and parsed once by the constructor.
  nlohmann::json run, mesh, solve, render, sweep, sim, optimize, verify, verify_case, rec_sweep, rec_sim;
  std::string sweep_dir, sim_dir, verify_dir, optimize_dir, render_dir;  ///< "" / "stage/" where found; "-" if not
  std::optional<common::CsvTable> table;  ///< the sweep's table.csv

 private:
  std::filesystem::path dir_;
  std::vector<std::string> found_, images_, notes_;
};

}  // namespace vca::report
