#pragma once
// Images of one solve (issue 5): flux_density.png, flux_density_mirror.png, saturation.png and
// render.json, through vca_render. Used by `vca render` and by `vca run` (prefix "render/").
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <vca/common/output_dir.hpp>
#include <vca/casefile/case.hpp>
#include <vca/render/plot.hpp>

#include "solve_report.hpp"

namespace vca::app {

/// What to draw: the [render] section of the case (casefile::Case::render), then CLI overrides.
using casefile::RenderSettings;

/// "1920x1080" -> (1920, 1080); InputError naming @p option otherwise.
std::pair<int, int> parse_size(const std::string& text, const std::string& option);
/// "r0,r1,z0,z1" in mm -> Box [m]; InputError naming @p option otherwise.
mesh::Box parse_window_mm(const std::string& text, const std::string& option);

/// The fields the images draw, from the solution @p A on @p mesh (T3.14, T4.5): the flux
/// function psi = r A_phi per node (postproc::flux_function) and |B| per element node recovered
/// region by region (postproc::region_recovered_B: continuous inside a region, jumping across
/// regions, as B_t does at iron surfaces), in render::ElementField's layout.
struct ImageFields {
  std::vector<double> psi;    ///< [Wb/rad] per node
  std::vector<double> B_abs;  ///< [T] per element node (t * nb + k)
  render::ElementField B() const { return {B_abs}; }
};
ImageFields image_fields(const mesh::TriMesh& mesh, const Eigen::VectorXd& A);
/// How image_fields() recovers |B| (the "B_recovery" of render.json and frames.json).
inline constexpr const char* kBRecovery =
    "per element node: volume-weighted mean of B_h at the node over the elements of the same region "
    "(postproc::region_recovered_B, T3.14)";

/// The coil named @p coil in problem @p p as the images draw it. In a band mesh (the sweep's,
/// and `vca solve`/`vca render`'s since issue 11.3) the coil is a window in its travel band, no
/// region: it is drawn as an outline and the band's own outline is left out (copper or air on
/// both sides, mu_0: no physical boundary). No window: the coil is a region (outlined as such).
struct CoilOutline {
  std::optional<mesh::Box> window;
  std::string band;  ///< the band region's name
};
CoilOutline coil_outline(const mesh::Problem& p, const std::string& coil);

/// Render the solve @p run and write `<prefix>flux_density.png`, `<prefix>saturation.png`,
/// `<prefix>flux_density_mirror.png` (if settings.mirror_image) and `<prefix>render.json`.
/// Returns the JSON written.
nlohmann::ordered_json write_render_outputs(common::OutputDir& out, const std::string& prefix, const casefile::Case& c,
                                            const SolveRun& run, const RenderSettings& settings);

}  // namespace vca::app
