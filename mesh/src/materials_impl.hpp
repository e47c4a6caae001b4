#pragma once
#include <filesystem>
#include <string>

#include <vca/common/toml_reader.hpp>
#include <vca/mesh/case_file.hpp>

namespace vca::mesh {
/// Parse one material table (library or case). @p builtin: bh_csv names a compiled-in table.
MaterialSpec parse_material(TomlReader& r, const std::string& name, const std::filesystem::path& base_dir,
                            bool builtin);
}  // namespace vca::mesh
