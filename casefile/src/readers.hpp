#pragma once
// The section readers of load_case() (private to vca_casefile). Each reads one top-level section
// of the parsed document strictly (finish(): unknown keys are errors) and returns SI structs.
#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include <toml++/toml.h>

#include <vca/casefile/case.hpp>

#include "toml_reader.hpp"

namespace vca::casefile::detail {

/// Apply `--set` overrides to a parsed document (overrides.cpp).
void apply_overrides(toml::table& root, const std::vector<std::string>& overrides, const std::string& file);

/// The table of top-level section @p key, nullptr if absent; InputError if it is not a table.
const toml::table* section(const toml::table& root, const std::string& file, const std::string& key);

/// One material table (library or case). @p builtin: bh_csv names a compiled-in table.
mesh::MaterialSpec read_material(TomlReader& r, const std::string& name, const std::filesystem::path& base_dir,
                                 bool builtin);
/// [cvca] or [[region]]/[[coil]]/[[magnet]], [materials], [mesh], [boundary], [sweep], [case].
mesh::Model read_model(TomlReader& top, const std::filesystem::path& file, SweepSpec& sweep, MeshSpec& as_read);
/// [[body]] (none: empty); names checked against the regions and coils of @p pb.
std::vector<postproc::BodySpec> read_bodies(TomlReader& top, const mesh::Problem& pb);
/// [[probe]] and [[line]] (none: an empty set).
postproc::ProbeSet read_probes(TomlReader& top);
solver::SolverOptions read_solver(const toml::table& root, const std::string& file);
postproc::PostprocOptions read_postproc(const toml::table& root, const std::string& file);
RenderSettings read_render(const toml::table& root, const std::string& file);
/// [design] (absent: every default); N and the materials default to @p cvca's.
design::DesignSettings read_design(const toml::table& root, const std::string& file,
                                   const std::map<std::string, mesh::MaterialSpec>& materials,
                                   const mesh::CvcaParams* cvca);
/// [refine] (absent: every default).
design::RefineOptions read_refine(const toml::table& root, const std::string& file);
/// [tolerance] (absent: nullopt).
std::optional<uncertainty::ToleranceSpec> read_tolerance(const toml::table& root, const std::string& file);
/// [dynamics] (absent: the paper's defaults). The coil diameter comes from @p cvca (2 x outer
/// coil radius) if given, else from dynamics.thermal.coil_diameter_mm. Relative paths are resolved
/// against the case file's folder.
dynamics::DynamicsParams read_dynamics(const toml::table& root, const std::filesystem::path& file,
                                       const mesh::CvcaParams* cvca);

}  // namespace vca::casefile::detail
