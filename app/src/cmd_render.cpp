// vca render CASE [--x MM] [-o DIR] [--size WxH] [--window r0,r1,z0,z1] [--no-mirror]: mesh and
// solve the case at coil position x, then draw flux_density.png, flux_density_mirror.png and
// saturation.png with OSMesa (issue 5) plus render.json. Options override the case's [render].
#include "commands.hpp"

#include <vca/common/output_dir.hpp>
#include <vca/common/units.hpp>
#include <vca/casefile/case.hpp>

#include <fmt/format.h>

#include "render_stage.hpp"
#include "solve_report.hpp"

namespace vca::app {

void register_render(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand(
      "render", "Solve a case and draw its field: flux_density.png, flux_density_mirror.png, saturation.png, render.json");
  struct Opts {
    std::string case_file;
    std::string out = "out/render";
    std::optional<double> x_mm;
    std::optional<std::string> size, window;
    bool no_mirror = false;
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("CASE", o->case_file, "Case file (TOML)")->required();
  cmd->add_option("--x", o->x_mm, "Coil position [mm] (default: the case's x_mm)");
  cmd->add_option("-o,--out", o->out, "Output directory")->capture_default_str();
  cmd->add_option("--size", o->size, "Image size WIDTHxHEIGHT [px] (default [render] size_px, 1920x1080)");
  cmd->add_option("--window", o->window, "View window r0,r1,z0,z1 [mm] (default: the actuator and some air)");
  cmd->add_flag("--no-mirror", o->no_mirror, "Do not write flux_density_mirror.png");
  cmd->callback([o, &action] {
    action = [o] {
      const casefile::Case c = casefile::load_case(o->case_file);
      // Options are checked before the (long) solve: bad input writes nothing.
      RenderSettings settings = c.render;
      if (o->size) std::tie(settings.options.width, settings.options.height) = parse_size(*o->size, "--size");
      if (o->window) settings.options.window = parse_window_mm(*o->window, "--window");
      if (o->no_mirror) settings.mirror_image = false;
      const double x = o->x_mm ? *o->x_mm * common::units::mm : c.default_x();
      if (o->x_mm) c.model.check_position(x, "--x");  // as the case's x_mm: finite, in the stroke
      const SolveRun run = run_solve(c, x);
      common::OutputDir out(o->out);
      const auto j = write_render_outputs(out, "", c, run, settings);
      out.commit();
      fmt::print("render: x = {:.1f} mm, |B| up to {:.3f} T in view, {} flux lines ({:.3g} Wb apart), "
                 "iron max {:.3f} T = {:.2f} x knee{} -> {}\n",
                 x / common::units::mm, j["B_max_in_view_T"].get<double>(), j["flux_lines"].get<std::size_t>(),
                 j["flux_per_line_Wb"].get<double>(), j["saturation"]["max_B_T"].get<double>(),
                 j["saturation"]["max_ratio"].get<double>(), j["saturation"]["saturated"].get<bool>() ? " (SATURATED)" : "",
                 o->out);
      return 0;
    };
  });
}

}  // namespace vca::app
