#pragma once
// TOML case files (docs/case-format.md): the only module that reads them. load_case() reads and
// checks every section at once and hands out plain option structs; the libraries below
// (mesh, solver, postproc, graphics, design, dynamics) never see the parsed document, and toml++
// stays private to this module. Millimetres, A/mm^2, degrees and Celsius are converted to SI
// here (factors from common/units.hpp) and nowhere else on the input side.
//
//   const casefile::Case c = casefile::load_case("cases/paper_cvca.toml");
//   postproc::run_sweep(c.model, casefile::sweep_options(c));
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <vca/design/refine.hpp>
#include <vca/design/settings.hpp>
#include <vca/design/verify.hpp>
#include <vca/dynamics/params.hpp>
#include <vca/mesh/model.hpp>
#include <vca/postproc/body_force.hpp>
#include <vca/postproc/postproc_options.hpp>
#include <vca/postproc/probe.hpp>
#include <vca/postproc/sweep.hpp>
#include <vca/postproc/sweep_plots.hpp>
#include <vca/render/plot.hpp>
#include <vca/solver/solver_options.hpp>
#include <vca/uncertainty/tolerance_spec.hpp>

namespace vca::casefile {

/// [sweep]: positions and currents.
struct SweepSpec {
  std::vector<double> x;         ///< coil positions [m]
  std::vector<double> currents;  ///< currents per turn [A]; empty = the case's own current
  bool error_estimate = true;    ///< sweep.json error_estimate (T3.17): a mesh pair at a few positions
  std::size_t error_positions = 3;
};

/// [render]: image size, window, flux lines, colour-bar top, mirror image.
struct RenderSettings {
  render::PlotOptions options;  ///< size, window [m], flux lines, colour-bar top
  bool mirror_image = true;     ///< also write flux_density_mirror.png (the full r-z plane)
};

/// [mesh] and [boundary] as written (before the automatic domain and sizes are filled in), so
/// that other geometries (verification candidates) are meshed with the case's controls.
struct MeshSpec {
  mesh::MeshControls controls;
  mesh::BoundarySpec boundary;
};

struct Case {
  std::filesystem::path file;
  mesh::Model model;                     ///< [cvca] or [[region]]/[[coil]]/[[magnet]], [materials], [mesh], [boundary]
  SweepSpec sweep;                       ///< [sweep]
  MeshSpec mesh_spec;                    ///< [mesh], [boundary] as read
  solver::SolverOptions solver;          ///< [solver]
  postproc::PostprocOptions post;        ///< [postproc]
  RenderSettings render;                 ///< [render]
  postproc::ProbeSet probes;             ///< [[probe]], [[line]]
  std::vector<postproc::BodySpec> bodies;  ///< [[body]]: force on these (solve.json `bodies`)
  std::optional<design::DesignSettings> design;      ///< [design], if the case has one
  std::optional<dynamics::DynamicsParams> dynamics;  ///< [dynamics], if the case has one
  std::optional<design::RefineOptions> refine;       ///< [refine], if the case has one (`vca refine`)
  std::vector<std::string> overrides;    ///< the `--set` overrides applied to the file
  std::optional<uncertainty::ToleranceSpec> tolerance;  ///< [tolerance], if the case has one

  const std::string& name() const { return model.name; }
  double default_x() const { return model.default_x(); }
};

/// Read, convert and validate a case file: every section, strictly (a misspelt key is an error
/// naming the file, key and line), with the default overrides (set_default_overrides) applied
/// first. Throws InputError on any problem.
Case load_case(const std::filesystem::path& file);

/// One `--set section.key=value` override: the key path and the value as TOML text.
struct Override {
  std::vector<std::string> path;
  std::string value;
};
/// Parse "section.key=value" (the value a TOML value; a plain word is a string). InputError
/// (key "--set") for a malformed override.
Override parse_override(const std::string& text);
/// The overrides every load_case() applies (the command line's `--set`, issue 13.8): each
/// replaces or adds the key in the parsed file before it is read, so the case's own checks apply
/// to it. Checked here (InputError for a malformed one). Process-wide, like the log level.
void set_default_overrides(std::vector<std::string> overrides);
std::vector<std::string> default_overrides();

/// The [design] settings of @p c: its own section, or every default (the paper's problem) with
/// N and the materials from its [cvca]. Throws InputError (e.g. no usable magnet material).
design::DesignSettings design_settings(const Case& c);

/// The [dynamics] parameters of a file that may hold only [dynamics] (the tables come from
/// elsewhere): a case with geometry is loaded whole; otherwise only [dynamics] is read (its
/// thermal section must then give the coil diameter).
dynamics::DynamicsParams read_dynamics_file(const std::filesystem::path& file);

/// Sweep options from the case: its positions, currents, [solver] and [postproc].
postproc::SweepOptions sweep_options(const Case& c);
/// Sweep chart options from the case: the force requirement F_N of its own [design] section (none
/// without one: a default requirement is not the case's).
postproc::SweepPlotOptions sweep_plot_options(const Case& c);

/// Verification options from the case: [solver], [postproc], its materials, [mesh] and
/// [boundary] as written, the requirement F_N and P_max_W of design_settings(c).
design::VerifyOptions verify_options(const Case& c);

/// The [refine] options of @p c: its own section or every default (docs/case-format.md).
design::RefineOptions refine_options(const Case& c);

/// The built-in material library (cases/materials/library.toml, compiled in).
std::map<std::string, mesh::MaterialSpec> material_library();

}  // namespace vca::casefile
