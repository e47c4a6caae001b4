// load_case(): the whole case file, every section read and checked before any work starts.
#include "readers.hpp"

#include <vca/common/error.hpp>

#include <fmt/format.h>

namespace vca::casefile {

const toml::table* detail::section(const toml::table& root, const std::string& file, const std::string& key) {
  const toml::node* node = root.get(key);
  if (node == nullptr) return nullptr;
  const toml::table* table = node->as_table();
  if (table == nullptr)
    throw common::InputError(file, key, static_cast<int>(node->source().begin.line),
                     fmt::format("must be a table ([{}])", key));
  return table;
}

namespace {
Case load_case_impl(const std::filesystem::path& file);
}

// An error in a key that an override set is reported as the override's (no file line).
Case load_case(const std::filesystem::path& file) {
  try {
    return load_case_impl(file);
  } catch (const common::InputError& e) {
    for (const auto& text : default_overrides()) {
      const Override o = parse_override(text);
      std::string path;
      for (std::size_t i = 0; i < o.path.size(); ++i) path += (i ? "." : "") + o.path[i];
      if (e.key() == path || e.key().rfind(path + ".", 0) == 0 || e.key().rfind(path + "[", 0) == 0)
        throw common::InputError(e.file(), e.key(), 0, fmt::format("{} (set on the command line: --set {})", e.reason(), text));
    }
    throw;
  }
}

namespace {
Case load_case_impl(const std::filesystem::path& file) {
  Case c;
  c.file = file;
  const std::string fname = file.string();
  toml::table root = TomlReader::parse_file(file);
  c.overrides = default_overrides();
  const bool empty_file = root.empty();
  detail::apply_overrides(root, c.overrides, fname);
  if (empty_file)
    throw common::InputError(fname, "", 0,
                             "the case file is empty (it needs a [cvca] block or [[region]] tables; "
                             "see docs/case-format.md)");
  TomlReader top(fname, root);
  c.model = detail::read_model(top, file, c.sweep, c.mesh_spec);
  c.probes = detail::read_probes(top);
  c.bodies = detail::read_bodies(top, c.model.base);
  c.solver = detail::read_solver(root, fname);
  c.post = detail::read_postproc(root, fname);
  c.render = detail::read_render(root, fname);
  const mesh::CvcaParams* cvca = c.model.cvca ? &*c.model.cvca : nullptr;
  if (detail::section(root, fname, "design")) c.design = detail::read_design(root, fname, c.model.base.materials, cvca);
  if (detail::section(root, fname, "dynamics")) c.dynamics = detail::read_dynamics(root, file, cvca);
  if (detail::section(root, fname, "refine")) c.refine = detail::read_refine(root, fname);
  c.tolerance = detail::read_tolerance(root, fname);
  for (const char* s : {"solver", "postproc", "render", "design", "dynamics", "refine", "tolerance"}) top.accept(s);
  top.finish();
  return c;
}
}  // namespace

design::DesignSettings design_settings(const Case& c) {
  if (c.design) return *c.design;
  static const toml::table empty;
  return detail::read_design(empty, c.file.string(), c.model.base.materials, c.model.cvca ? &*c.model.cvca : nullptr);
}

dynamics::DynamicsParams read_dynamics_file(const std::filesystem::path& file) {
  const toml::table root = TomlReader::parse_file(file);
  if (root.contains("cvca") || root.contains("region")) {
    Case c = load_case(file);
    if (c.dynamics) return *c.dynamics;
    return detail::read_dynamics(root, file, c.model.cvca ? &*c.model.cvca : nullptr);
  }
  TomlReader top(file.string(), root);
  dynamics::DynamicsParams p = detail::read_dynamics(root, file, nullptr);
  top.accept("dynamics");
  top.accept("case");
  top.finish();
  return p;
}

design::VerifyOptions verify_options(const Case& c) {
  const design::DesignSettings s = design_settings(c);
  design::VerifyOptions o;
  o.solver = c.solver;
  o.post = c.post;
  o.materials = c.model.base.materials;
  o.mesh_controls = c.mesh_spec.controls;
  o.boundary = c.mesh_spec.boundary;
  o.source = c.file.string();
  o.F_required = s.spec.F;
  o.P_max = s.spec.P_max;
  return o;
}

postproc::SweepPlotOptions sweep_plot_options(const Case& c) {
  postproc::SweepPlotOptions o;
  if (c.design) o.F_required = c.design->spec.F;
  return o;
}

postproc::SweepOptions sweep_options(const Case& c) {
  postproc::SweepOptions o;
  o.x = c.sweep.x;
  o.currents = c.sweep.currents;
  o.error_estimate = c.sweep.error_estimate;
  o.error_positions = c.sweep.error_positions;
  o.solver = c.solver;
  o.post = c.post;
  return o;
}

}  // namespace vca::casefile
