// Material descriptions from TOML: the built-in library (cases/materials/library.toml, compiled in)
// and a case's own [materials.NAME] tables. Keys: docs/case-format.md, "[materials]".
#include "readers.hpp"

#include <vca/common/constants.hpp>
#include <vca/common/csv.hpp>
#include <vca/common/error.hpp>
#include <vca/common/units.hpp>

#include <sstream>

#include <fmt/format.h>

namespace vca::casefile::data {
extern const char* const material_library_toml;  // material_library_data.cpp (generated)
extern const char* const steel_1010_bh_csv;
}  // namespace vca::casefile::data

namespace vca::casefile {

using namespace vca::mesh;

namespace {

void read_bh_csv(const common::CsvTable& t, const std::string& source, MaterialSpec& m) {
  if (t.columns.size() < 2)
    throw common::InputError(source, "", 1, "B-H table needs two columns: H_A_per_m, B_T");
  const int ch = t.column("H_A_per_m"), cb = t.column("B_T");
  if (ch < 0 || cb < 0) throw common::InputError(source, "", 1, "B-H table columns must be named H_A_per_m and B_T");
  m.bh_H = t.values("H_A_per_m", source);
  m.bh_B = t.values("B_T", source);
}

}  // namespace

MaterialSpec detail::read_material(TomlReader& r, const std::string& name, const std::filesystem::path& base_dir,
                            bool builtin) {
  MaterialSpec m;
  m.name = name;
  const std::string type = r.get_choice("type", {"linear", "nonlinear", "magnet"}, "linear");
  m.source = r.get_string("source", "");
  m.density = r.get_nonnegative("density_kg_per_m3", 0.0);
  m.resistivity = r.get_nonnegative("resistivity_ohm_m", 0.0);
  m.alpha_R = r.get_double("alpha_R_per_K", 0.0);
  if (type == "linear") {
    m.kind = MaterialKind::Linear;
    m.mu_r = r.get_positive("mu_r", 1.0);
    m.B_knee = r.get_positive("B_knee_T", 1.5);
  } else if (type == "nonlinear") {
    m.kind = MaterialKind::Nonlinear;
    m.B_knee = r.get_positive("B_knee_T", 1.5);
    const bool has_csv = r.has("bh_csv"), has_arrays = r.has("H_A_per_m") || r.has("B_T");
    if (has_csv == has_arrays)
      r.fail(has_csv ? "bh_csv" : "type", "a nonlinear material needs either bh_csv or both H_A_per_m and B_T");
    std::string key = "bh_csv";
    if (has_csv) {
      const std::string file = r.get_string("bh_csv");
      if (builtin) {
        if (file != "steel_1010_bh.csv") r.fail("bh_csv", "unknown built-in table");
        std::istringstream in(data::steel_1010_bh_csv);
        read_bh_csv(common::parse_csv(in, "cases/materials/steel_1010_bh.csv"), "cases/materials/steel_1010_bh.csv", m);
      } else {
        const std::filesystem::path p = base_dir / file;
        if (!std::filesystem::exists(p)) r.fail("bh_csv", fmt::format("file '{}' not found", p.string()));
        read_bh_csv(common::read_csv(p), p.string(), m);
      }
    } else {
      m.bh_H = r.get_double_array("H_A_per_m");
      m.bh_B = r.get_double_array("B_T");
      key = "H_A_per_m";
    }
    validate_bh_table(m.bh_H, m.bh_B, r.file(), r.key_path(key), r.line_of(key));
  } else {
    m.kind = MaterialKind::PermanentMagnet;
    m.Br = r.get_positive("Br_T");
    // Recoil permeability either directly or from the normal coercivity: mu_r = Br / (mu0 Hcb).
    if (r.has("mu_r") && r.has("Hc_kA_per_m")) r.fail("Hc_kA_per_m", "give mu_r or Hc_kA_per_m, not both");
    if (r.has("Hc_kA_per_m"))
      m.mu_r = m.Br / (common::constants::mu0 * r.get_positive("Hc_kA_per_m") * common::units::kA_per_m);
    else
      m.mu_r = r.get_positive("mu_r", 1.0);
    m.H_knee = r.get_double("H_knee_kA_per_m", 0.0) * common::units::kA_per_m;
    if (m.H_knee > 0) r.fail("H_knee_kA_per_m", "the demagnetisation knee field must be negative");
  }
  r.finish();
  return m;
}

std::map<std::string, MaterialSpec> material_library() {
  static const std::map<std::string, MaterialSpec> lib = [] {
    const toml::table t = toml::parse(data::material_library_toml);
    const std::string src = "cases/materials/library.toml";
    TomlReader top(src, t);
    std::map<std::string, MaterialSpec> out;
    for (const auto& [k, v] : t) {
      const std::string name(k.str());
      TomlReader r = top.sub(name);
      out.emplace(name, detail::read_material(r, name, {}, true));
    }
    top.finish();
    return out;
  }();
  return lib;
}

}  // namespace vca::casefile
