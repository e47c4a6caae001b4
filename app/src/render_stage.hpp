#pragma once
// Images of one solve (issue 5): flux_density.png, flux_density_mirror.png, saturation.png and
// render.json, through vca_render. Used by `vca render` and by `vca run` (prefix "render/").
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <vca/common/output_dir.hpp>
#include <vca/mesh/case_file.hpp>
#include <vca/render/plot.hpp>

#include "solve_report.hpp"

namespace vca::app {

/// What to draw: the [render] section of the case (docs/case-format.md), then CLI overrides.
struct RenderSettings {
  render::PlotOptions options;  ///< size, window [m], flux lines, colour-bar top
  bool mirror_image = true;     ///< also write flux_density_mirror.png (the full r-z plane)
};

/// [render] of @p c (strict: unknown keys are InputError with file, key, line).
RenderSettings read_render_settings(const mesh::Case& c);
/// "1920x1080" -> (1920, 1080); InputError naming @p option otherwise.
std::pair<int, int> parse_size(const std::string& text, const std::string& option);
/// "r0,r1,z0,z1" in mm -> Box [m]; InputError naming @p option otherwise.
mesh::Box parse_window_mm(const std::string& text, const std::string& option);

/// |B| for the images [T] per element node (render::ElementField layout): at node k of element t
/// the magnitude of the mean of B_h (solver::flux_density_at at that node) over the elements
/// of t's region around the node. Continuous inside a region, discontinuous across regions (B_t
/// jumps by mu_r at iron surfaces; averaging across would blur iron and air over one element).
/// Interim until the post-processor's recovery is available (then pass that instead).
std::vector<double> element_flux_density(const mesh::TriMesh& mesh, const Eigen::VectorXd& A);

/// Render the solve @p run and write `<prefix>flux_density.png`, `<prefix>saturation.png`,
/// `<prefix>flux_density_mirror.png` (if settings.mirror_image) and `<prefix>render.json`.
/// Returns the JSON written.
nlohmann::ordered_json write_render_outputs(OutputDir& out, const std::string& prefix, const mesh::Case& c,
                                            const SolveRun& run, const RenderSettings& settings);

}  // namespace vca::app
