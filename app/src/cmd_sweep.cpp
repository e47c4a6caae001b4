// vca sweep CASE [-o DIR] [--currents A,...] [--threads N] [--render [--size WxH] [--window ...]]:
// the K(x)/L(x) sweep (issue 4): force three ways, flux linkage, inductance two ways, k_B,
// saturation and the magnet's operating point at every position (and current); table.csv,
// sweep.json and the charts of sweep_plots.hpp (force.png, force_constant.png, ...). With
// --render also frames/frame_NNNN.png, one flux-density image per position on common scales,
// and frames/frames.json (issue 5, sweep_frames.hpp).
#include "commands.hpp"

#include <optional>
#include <string>
#include <tuple>

#include <vca/common/item_runner.hpp>
#include <vca/common/output_dir.hpp>
#include <vca/common/units.hpp>
#include <vca/casefile/case.hpp>
#include <vca/postproc/sweep.hpp>
#include <vca/postproc/sweep_plots.hpp>

#include <fmt/format.h>

#include "render_stage.hpp"
#include "parse_options.hpp"
#include "sweep_frames.hpp"

namespace vca::app {

void register_sweep(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand(
      "sweep", "K(x)/L(x) sweep over the stroke: table.csv, sweep.json (--render: frames/frame_NNNN.png, frames.json)");
  struct Opts {
    std::string case_file;
    std::string out = "out/sweep";
    std::optional<std::string> currents;
    unsigned threads = 0;
    bool render = false;
    std::optional<std::string> size, window;
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("CASE", o->case_file, "Case file (TOML)")->required();
  cmd->add_option("-o,--out", o->out, "Output directory")->capture_default_str();
  cmd->add_option("--currents", o->currents, "Currents per turn [A], comma-separated (default: the case's [sweep])");
  cmd->add_option("--threads", o->threads, "Worker threads (default: [postproc] threads, VCA_THREADS or the cores)");
  auto* render = cmd->add_flag("--render", o->render,
                               "Also draw one flux-density frame per position (first current): frames/frame_0000.png ... "
                               "and frames/frames.json, same window, colour bar and flux per line in every frame");
  cmd->add_option("--size", o->size, "Frame size WIDTHxHEIGHT [px] (default [render] size_px, 1920x1080)")->needs(render);
  cmd->add_option("--window", o->window, "Frame window r0,r1,z0,z1 [mm] (default [render] window_mm, else automatic)")
      ->needs(render);
  cmd->callback([o, &action] {
    action = [o] {
      const casefile::Case c = casefile::load_case(o->case_file);
      const std::vector<double> currents =
          o->currents ? parse_number_list(*o->currents, "--currents") : std::vector<double>{};
      // Render options are checked before the (long) sweep: bad input writes nothing.
      std::optional<RenderSettings> rs;
      if (o->render) {
        rs = c.render;
        if (o->size) std::tie(rs->options.width, rs->options.height) = parse_size(*o->size, "--size");
        if (o->window) rs->options.window = parse_window_mm(*o->window, "--window");
      }
      postproc::SweepOptions so = casefile::sweep_options(c);
      if (!currents.empty()) so.currents = currents;
      so.threads = o->threads;
      so.keep_solutions = o->render;
      so.distribute = true;  // over the ranks of an MPI job (issue 18); threads otherwise
      const postproc::SweepResult r = postproc::run_sweep(c.model, so);
      if (!common::item_runner().root()) return 0;  // an MPI worker rank: rank 0 writes
      common::OutputDir out(o->out);
      postproc::write_sweep_outputs(out, "", r);
      postproc::write_sweep_plots(out, "", r, casefile::sweep_plot_options(c));
      std::string frames;
      if (rs) {
        const auto j = write_sweep_frames(out, "", c, r, *rs);
        frames = fmt::format(", {} frames {}x{} (|B| 0..{:.3f} T, {:.3g} Wb per flux line, {:.0f} ms each)",
                             j["count"].get<std::size_t>(), j["width_px"].get<int>(), j["height_px"].get<int>(),
                             j["colorbar_T"][1].get<double>(), j["flux_per_line_Wb"].get<double>(),
                             1e3 * j["per_frame_s"]["all"].get<double>());
      }
      out.commit();
      double Kmin = 1e300, Kmax = -1e300;
      for (const auto& row : r.rows) Kmin = std::min(Kmin, row.K), Kmax = std::max(Kmax, row.K);
      fmt::print("sweep: {} positions x {} currents, {} unknowns (P{}), K {:.4g}..{:.4g} N/A, {:.2f} s on {} threads{} -> {}\n",
                 r.x.size(), r.currents.size(), r.dofs, r.mesh->order, Kmin, Kmax, r.timings.wall, r.threads, frames,
                 o->out);
      if (r.error_estimate) {
        // (T3.17) sweep.json error_estimate, in one line.
        std::string q;
        for (const auto& e : r.error_estimate->quantities)
          if (e.samples) q += fmt::format(" {} {:.1e}", e.name, e.max_rel);
        fmt::print("sweep: estimated max relative discretisation error{} (mesh pair at {} positions, {} unknowns, {:.2f} s)\n",
                   q, r.error_estimate->x.size(), r.error_estimate->dofs_fine, r.error_estimate->wall);
      }
      return 0;
    };
  });
}

}  // namespace vca::app
