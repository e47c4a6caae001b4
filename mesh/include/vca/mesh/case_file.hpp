#pragma once
// TOML case files (docs/case-format.md). A case is either a generic problem ([[region]],
// [[coil]], [[magnet]]) or a CVCA generated from the paper's design variables ([cvca]).
// Millimetres and A/mm^2 are converted to SI here and nowhere else.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include <vca/mesh/cvca.hpp>
#include <vca/mesh/problem.hpp>

namespace vca::mesh {

struct SweepSpec {
  std::vector<double> x;         ///< coil positions [m]
  std::vector<double> currents;  ///< currents per turn [A]; empty = the case's own current
};

struct Case {
  std::filesystem::path file;
  std::string name;
  std::string description;
  std::optional<CvcaParams> cvca;  ///< set for a [cvca] case
  Problem base;                    ///< generic: the problem; cvca: the problem at cvca->x
  SweepSpec sweep;
  /// The parsed document, kept so that other modules read their own sections ([solver],
  /// [postproc], [render], [design], [dynamics]) with a TomlReader.
  std::shared_ptr<toml::table> root;

  /// The problem with the coil at position @p x [m] (generic cases: coils' windows/regions
  /// are unchanged and x must be the case's own x).
  Problem problem_at(double x, CoilModel model = CoilModel::Conforming) const;
  double default_x() const { return cvca ? cvca->x : 0.0; }
};

/// Top-level sections that other modules parse; load_case() accepts them without reading.
inline const std::vector<std::string> downstream_sections = {"solver", "postproc", "render",
                                                            "design", "dynamics"};

/// Read, convert and validate a case file. Throws InputError on any problem.
Case load_case(const std::filesystem::path& file);

/// The built-in material library (cases/materials/library.toml, compiled in).
std::map<std::string, MaterialSpec> material_library();

}  // namespace vca::mesh
