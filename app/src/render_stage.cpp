#include "render_stage.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include <vca/common/error.hpp>
#include <vca/common/units.hpp>
#include <vca/postproc/nodal_field.hpp>
#include <vca/render/image.hpp>

namespace vca::app {

std::pair<int, int> parse_size(const std::string& text, const std::string& option) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  std::istringstream in(text);
  if (!(in >> w >> x >> h) || (x != 'x' && x != 'X') || (in >> extra) || w < 64 || h < 64 || w > 8192 || h > 8192)
    throw common::InputError("", option, 0, fmt::format("'{}' is not WIDTHxHEIGHT in pixels, each 64..8192", text));
  return {w, h};
}

mesh::Box parse_window_mm(const std::string& text, const std::string& option) {
  std::vector<double> v;
  std::istringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    try {
      std::size_t used = 0;
      v.push_back(std::stod(item, &used));
      if (item.find_first_not_of(" \t", used) != std::string::npos) v.clear(), v.resize(5);
    } catch (const std::exception&) {
      v.resize(5);
      break;
    }
  }
  if (v.size() != 4 || !(v[1] > v[0]) || !(v[3] > v[2]))
    throw common::InputError("", option, 0, fmt::format("'{}' is not r0,r1,z0,z1 in mm with r1 > r0 and z1 > z0", text));
  return {v[0] * common::units::mm, v[1] * common::units::mm, v[2] * common::units::mm, v[3] * common::units::mm};
}

CoilOutline coil_outline(const mesh::Problem& p, const std::string& coil) {
  for (const auto& cl : p.coils)
    if (cl.name == coil && cl.window && cl.region >= 0)
      return {cl.window, p.regions[static_cast<std::size_t>(cl.region)].name};
  return {};
}

ImageFields image_fields(const mesh::TriMesh& mesh, const Eigen::VectorXd& A) {
  ImageFields f;
  f.psi = postproc::flux_function(mesh, A);
  const std::vector<Eigen::Vector2d> B = postproc::region_recovered_B(mesh, A);
  f.B_abs.resize(B.size());
  for (std::size_t i = 0; i < B.size(); ++i) f.B_abs[i] = B[i].norm();
  return f;
}

nlohmann::ordered_json write_render_outputs(common::OutputDir& out, const std::string& prefix, const casefile::Case& c,
                                            const SolveRun& run, const RenderSettings& settings) {
  const auto t0 = std::chrono::steady_clock::now();
  const mesh::TriMesh& m = run.mesh;
  const Eigen::VectorXd& A = run.solution.A;
  const ImageFields fields = image_fields(m, A);
  const std::vector<double>& psi = fields.psi;
  const render::ElementField B = fields.B();
  // The coil of a band mesh: its window outlined at x, the band's edges left out (as the frames),
  // and the mesh the images are drawn on relabelled (shown_mesh): the band's triangles whose
  // centre lies in the window form a region "<coil> window" (grey on the saturation map, in the automatic
  // view window, as a conforming coil region was), the rest of the band is drawn as air. The
  // fields are computed on the solve's mesh (same triangles, so the same element-node layout).
  render::PlotOptions opt = settings.options;
  std::optional<mesh::Box> coil_window;
  mesh::TriMesh shown = m;
  if (run.at.setup.has_coil) {
    const CoilOutline co = coil_outline(run.problem, run.problem.coils[run.at.setup.coil].name);
    coil_window = co.window;
    if (co.window) {
      const auto band = std::find_if(shown.regions.begin(), shown.regions.end(),
                                     [&](const mesh::MeshRegion& r) { return r.name == co.band; });
      if (band != shown.regions.end()) {
        const int band_id = static_cast<int>(band - shown.regions.begin());
        const std::string window_region = run.problem.coils[run.at.setup.coil].name + " window";
        shown.regions.push_back({window_region, band->material, mesh::RegionKind::Normal});
        shown.regions[static_cast<std::size_t>(band_id)].kind = mesh::RegionKind::Background;
        const int coil_id = static_cast<int>(shown.regions.size()) - 1;
        for (std::size_t t = 0; t < shown.num_triangles(); ++t) {
          if (shown.tri_region[t] != band_id) continue;
          const auto& tr = shown.tri[t];
          const mesh::Point g = (shown.nodes[static_cast<std::size_t>(tr[0])] + shown.nodes[static_cast<std::size_t>(tr[1])] +
                                 shown.nodes[static_cast<std::size_t>(tr[2])]) / 3.0;
          if (co.window->contains(g)) shown.tri_region[t] = coil_id;
        }
        opt.hidden_outlines.push_back(window_region);
      }
      opt.outlines.push_back(mesh::Polygon::rectangle(*co.window));
      opt.hidden_outlines.push_back(co.band);
    }
  }
  // One knee (PostprocOptions::knee: [postproc] B_knee_T, else the material's), as the verdict.
  auto sat = render::saturation_regions(shown, run.problem.materials);
  for (std::size_t k = 0; k < sat.size() && k < shown.regions.size(); ++k)
    if (sat[k].is_iron) sat[k].knee = c.post.knee(run.problem.materials.at(shown.regions[k].material));
  const postproc::SaturationReport& verdict = run.at.row.sat;

  const double current = run.problem.coils.empty() ? 0.0 : run.problem.coils.front().current;
  opt.title = run.problem.coils.empty() ? fmt::format("{}: x = {:.1f} mm", c.model.name, run.x / common::units::mm)
                                        : render::plot_title(c.model.name, run.x, current);
  render::PlotOptions sat_opt = opt;
  sat_opt.title = opt.title + " - " + saturation_verdict_text(verdict);
  render::Renderer renderer;
  const auto fd = renderer.flux_density(shown, psi, B, opt);
  const auto sa = renderer.saturation(shown, psi, B, sat, sat_opt);
  std::optional<render::FluxDensityImage> mi;
  if (settings.mirror_image) {
    render::PlotOptions mo = opt;
    mo.mirror = true;
    if (mo.window) mo.window->r0 = std::min(mo.window->r0, -mo.window->r1);
    mi = renderer.flux_density(shown, psi, B, mo);
  }
  auto png = [&](const std::string& name, const render::Image& img) {
    out.write(prefix + name, [&](std::ostream& s) { render::write_png(img, s); });
  };
  png("flux_density.png", fd.image);
  png("saturation.png", sa.image);
  if (mi) png("flux_density_mirror.png", mi->image);

  const auto& w = fd.frame.window;
  nlohmann::ordered_json j;
  j["case"] = c.model.name;
  j["x_mm"] = run.x / common::units::mm;
  j["I_A"] = current;
  j["width_px"] = opt.width;
  j["height_px"] = opt.height;
  j["window_mm"] = {w.r0 / common::units::mm, w.r1 / common::units::mm, w.z0 / common::units::mm, w.z1 / common::units::mm};
  j["colorbar_max_T"] = fd.frame.cbar_hi;
  j["B_max_in_view_T"] = fd.B_max_in_view;
  j["flux_per_line_Wb"] = 2 * std::numbers::pi * fd.dpsi;
  j["flux_lines"] = fd.psi_levels.size();
  j["sub_triangles"] = fd.sub_triangles;
  nlohmann::ordered_json sj;
  sj["iron"] = sa.any_iron;
  sj["max_B_T"] = sa.max_B;
  sj["max_ratio"] = sa.max_ratio;
  sj["max_r_mm"] = sa.max_at.x() / common::units::mm;
  sj["max_z_mm"] = sa.max_at.y() / common::units::mm;
  sj["max_region"] = sa.max_region >= 0 ? shown.regions[static_cast<std::size_t>(sa.max_region)].name : "";
  sj["knee_T"] = sa.max_region >= 0 ? sat[static_cast<std::size_t>(sa.max_region)].knee : 0.0;
  // (T3.16) saturated is the one verdict (as solve.json and sweep.json); the nodal maximum above
  // the knee anywhere, its meaning before, is above_knee_anywhere.
  sj["saturated"] = verdict.saturated;
  sj["above_knee_anywhere"] = sa.saturated;
  sj["worst_region"] = verdict.iron.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(verdict.sat_region);
  sj["worst_fraction"] = verdict.iron.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(verdict.sat_region_fraction);
  sj["max_note"] = "max_B_T, max_ratio: the maximum of the recovered nodal |B| / knee over iron nodes (pointwise, "
                   "singular at re-entrant corners; never decides the verdict)";
  sj["verdict"] = saturation_verdict_json(verdict);
  sj["title"] = sat_opt.title;
  j["saturation"] = sj;
  if (coil_window) {
    const mesh::Box& b = *coil_window;
    j["coil_window_mm"] = {b.r0 / common::units::mm, b.r1 / common::units::mm, b.z0 / common::units::mm, b.z1 / common::units::mm};
  }
  nlohmann::ordered_json files = {prefix + "flux_density.png", prefix + "saturation.png"};
  if (mi) files.push_back(prefix + "flux_density_mirror.png");
  j["files"] = files;
  j["B_recovery"] = kBRecovery;
  j["wall_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.write_text(prefix + "render.json", j.dump(2) + "\n");
  return j;
}

}  // namespace vca::app
