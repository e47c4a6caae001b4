#include "sweep_frames.hpp"

#include <chrono>
#include <cmath>
#include <future>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include <vca/common/log.hpp>
#include <vca/common/progress.hpp>
#include <vca/common/units.hpp>
#include <vca/render/image.hpp>
#include <vca/render/plot.hpp>
#include <vca/render/series.hpp>

namespace vca::app {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// Decimals of x [mm] in the titles: 1 (as `vca render`), more while neighbouring positions
/// would print alike (up to 4).
int title_decimals(const std::vector<double>& x) {
  for (int d = 1; d < 4; ++d) {
    bool distinct = true;
    for (std::size_t i = 1; i < x.size() && distinct; ++i)
      distinct = fmt::format("{:.{}f}", x[i - 1] / common::units::mm, d) != fmt::format("{:.{}f}", x[i] / common::units::mm, d);
    if (distinct) return d;
  }
  return 4;
}

}  // namespace

// Two passes over the frames: the ranges of every frame (SeriesScale), then the images. The
// recovery of |B| is redone in the second pass rather than kept: three numbers per triangle
// instead of a full field per frame. One Renderer (OSMesa context) on this thread; the PNG of
// frame i is encoded and written on a second thread while frame i + 1 is drawn (the files are
// the same either way).
nlohmann::ordered_json write_sweep_frames(common::OutputDir& out, const std::string& prefix, const casefile::Case& c,
                                          const postproc::SweepResult& r, const RenderSettings& settings) {
  const auto t_start = Clock::now();
  if (r.A.size() != r.rows.size()) throw std::logic_error("write_sweep_frames: the sweep kept no solutions");
  const mesh::TriMesh& m = *r.mesh;
  const std::size_t n = r.x.size();  // rows 0..n-1: the first current, x ascending
  const std::string dir = prefix + "frames/";
  auto file_name = [](std::size_t i) { return fmt::format("frame_{:04d}.png", i); };

  common::Progress progress(fmt::format("render {} frames", n), 2 * n);
  render::Renderer renderer;
  render::PlotOptions base = settings.options;
  base.mirror = false;
  render::SeriesScale scale(m, base);
  double t_recovery = 0, t_render = 0, t_png = 0;
  for (std::size_t i = 0; i < n; ++i) {
    auto t0 = Clock::now();
    const ImageFields f = image_fields(m, r.A[i]);
    t_recovery += since(t0);
    scale.add(f.psi, f.B());
    progress.tick();
  }
  const render::PlotOptions fixed = scale.options(renderer);

  const int decimals = title_decimals(r.x);
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  double cbar_hi = 0, flux_per_line = 0;
  render::PlotFrame frame0;
  std::future<void> png;  // the previous frame's PNG (declared after what it captures)
  for (std::size_t i = 0; i < n; ++i) {
    const postproc::SweepRow& row = r.rows[i];
    auto t0 = Clock::now();
    const ImageFields f = image_fields(m, r.A[i]);
    t_recovery += since(t0);
    render::PlotOptions o = fixed;
    o.title = fmt::format("{}: x = {:.{}f} mm, I = {:.2f} A", r.case_name, row.x / common::units::mm, decimals, row.I);
    const CoilOutline co = coil_outline(c.model.problem_at(row.x, c.model.cvca ? mesh::CoilModel::Band : mesh::CoilModel::Conforming), r.coil_name);
    const std::optional<mesh::Box>& coil = co.window;
    if (coil) {
      o.outlines = {mesh::Polygon::rectangle(*coil)};
      o.hidden_outlines.push_back(co.band);
    }
    t0 = Clock::now();
    render::FluxDensityImage img = renderer.flux_density(m, f.psi, f.B(), o);
    t_render += since(t0);
    // PNG encoding (as long as the drawing) on the second core while the next frame is drawn.
    if (png.valid()) png.get();  // one frame in flight; rethrows a failed write
    png = std::async(std::launch::async, [&out, &t_png, name = dir + file_name(i), image = std::move(img.image)] {
      const auto tp = Clock::now();
      out.write(name, [&](std::ostream& s) { render::write_png(image, s); });
      t_png += since(tp);
    });
    if (i == 0) frame0 = img.frame;
    cbar_hi = img.frame.cbar_hi;
    flux_per_line = 2 * std::numbers::pi * img.dpsi;
    nlohmann::ordered_json e;
    e["file"] = file_name(i);
    e["x_mm"] = row.x / common::units::mm;
    e["I_A"] = row.I;
    e["colorbar_T"] = {img.frame.cbar_lo, img.frame.cbar_hi};
    e["flux_per_line_Wb"] = flux_per_line;
    e["flux_lines"] = img.psi_levels.size();
    e["B_max_in_view_T"] = img.B_max_in_view;
    if (coil)
      e["coil_window_mm"] = {coil->r0 / common::units::mm, coil->r1 / common::units::mm, coil->z0 / common::units::mm, coil->z1 / common::units::mm};
    list.push_back(std::move(e));
    progress.tick();
  }
  if (png.valid()) png.get();
  progress.done();

  const auto& w = frame0.window;
  const auto& rs = settings.options;
  nlohmann::ordered_json j;
  j["case"] = r.case_name;
  j["naming"] = "frame_NNNN.png: NNNN = row of table.csv (x ascending, first current), from 0, 4 digits";
  j["count"] = n;
  j["I_A"] = r.currents.front();
  j["width_px"] = fixed.width;
  j["height_px"] = fixed.height;
  j["window_mm"] = {w.r0 / common::units::mm, w.r1 / common::units::mm, w.z0 / common::units::mm, w.z1 / common::units::mm};
  j["colorbar_T"] = {0.0, cbar_hi};
  j["colorbar_max_from"] = rs.B_max ? "[render] B_max_T" : "max over frames of |B| in view";
  j["colorbar_px"] = {frame0.cbar_x0, frame0.cbar_y0, frame0.cbar_x1, frame0.cbar_y1};
  j["plot_px"] = {frame0.x0, frame0.y0, frame0.x1, frame0.y1};
  j["flux_per_line_Wb"] = flux_per_line;
  j["flux_per_line_from"] = rs.flux_per_line
                                ? "[render] flux_per_line_Wb"
                                : fmt::format("1-2-5 value nearest to the flux range in view over frames / {}", rs.flux_lines);
  j["B_recovery"] = kBRecovery;
  j["coil"] = r.coil_name;
  j["frames"] = std::move(list);
  const double wall = since(t_start);
  j["wall_s"] = wall;
  j["per_frame_s"] = {{"recovery_twice", t_recovery / n}, {"render", t_render / n}, {"png", t_png / n}, {"all", wall / n}};
  out.write_text(dir + "frames.json", j.dump(2) + "\n");
  common::log::debug("frames: {} x {:.1f} ms (recovery x2 {:.1f}, render {:.1f}, png {:.1f})", n, 1e3 * wall / n,
             1e3 * t_recovery / n, 1e3 * t_render / n, 1e3 * t_png / n);
  return j;
}

}  // namespace vca::app
