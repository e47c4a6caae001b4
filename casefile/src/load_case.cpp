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

Case load_case(const std::filesystem::path& file) {
  Case c;
  c.file = file;
  const std::string fname = file.string();
  const toml::table root = TomlReader::parse_file(file);
  if (root.empty())
    throw common::InputError(fname, "", 0,
                             "the case file is empty (it needs a [cvca] block or [[region]] tables; "
                             "see docs/case-format.md)");
  TomlReader top(fname, root);
  c.model = detail::read_model(top, file, c.sweep, c.mesh_spec);
  c.solver = detail::read_solver(root, fname);
  c.post = detail::read_postproc(root, fname);
  c.render = detail::read_render(root, fname);
  const mesh::CvcaParams* cvca = c.model.cvca ? &*c.model.cvca : nullptr;
  if (detail::section(root, fname, "design")) c.design = detail::read_design(root, fname, c.model.base.materials, cvca);
  if (detail::section(root, fname, "dynamics")) c.dynamics = detail::read_dynamics(root, file, cvca);
  c.tolerance = detail::read_tolerance(root, fname);
  for (const char* s : {"solver", "postproc", "render", "design", "dynamics", "tolerance"}) top.accept(s);
  top.finish();
  return c;
}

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
