// vca optimize CASE [-o DIR] [--seed N]: the paper's section 2.2. NSGA-II on the analytic CVCA
// model of [design] (docs/case-format.md), then pareto.csv, optimize.json, pareto.png.
#include "commands.hpp"

#include <memory>
#include <optional>

#include <fmt/format.h>

#include <vca/common/output_dir.hpp>
#include <vca/common/progress.hpp>
#include <vca/common/units.hpp>
#include <vca/design/optimize.hpp>
#include <vca/design/settings.hpp>
#include <vca/casefile/case.hpp>

namespace vca::app {

void register_optimize(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand(
      "optimize", "NSGA-II on the analytic CVCA model ([design]): pareto.csv, optimize.json, pareto.png");
  struct Opts {
    std::string case_file;
    std::string out = "out/optimize";
    std::optional<long long> seed;
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("CASE", o->case_file, "Case file (TOML) with a [design] section (defaults: the paper's)")->required();
  cmd->add_option("-o,--out", o->out, "Output directory")->capture_default_str();
  cmd->add_option("--seed", o->seed, "Random seed (overrides [design] seed)")->check(CLI::NonNegativeNumber);
  cmd->callback([o, &action] {
    action = [o] {
      const casefile::Case c = casefile::load_case(o->case_file);
      design::DesignSettings s = casefile::design_settings(c);
      if (o->seed) s.nsga.seed = static_cast<std::uint64_t>(*o->seed);
      common::OutputDir out(o->out);  // created before the run: nothing is written unless it succeeds
      common::Progress bar("optimize", s.nsga.max_generations);
      const auto res = design::run_optimize(s, [&](std::size_t, double) {
        bar.tick();
        return true;
      });
      bar.done();
      design::write_optimize_outputs(res, out);
      out.commit();
      const auto& d = res.front[res.selected].design;
      const auto& g = res.rounded.geo;
      fmt::print("optimize: {} generations, {} evaluations, {:.2f} s, {} ({})\n", res.nsga.generations,
                 res.nsga.evaluations, res.wall_s, res.nsga.converged ? "converged" : "not converged",
                 res.nsga.stop_reason);
      if (res.polish)
        fmt::print("  front: {} designs, hypervolume {:.6g} mm^3 = {:.2f} % of the exact front's "
                   "(NSGA-II {:.2f} %, polished in {:.2f} s: {} solves)\n",
                   res.front.size(), res.hv_front / common::units::mm3, 100.0 * res.hv_front / res.hv_analytic,
                   100.0 * res.nsga.hv_history.back() / res.hv_analytic, res.polish_wall_s, res.polish->solves);
      else
        fmt::print("  front: {} designs, hypervolume {:.6g} mm^3 = {:.2f} % of the exact front's\n", res.front.size(),
                   res.hv_front / common::units::mm3, 100.0 * res.hv_front / res.hv_analytic);
      fmt::print("  selected: r = {:.2f}, g = {:.2f}, r_m = {:.2f} mm (B_g {:.3f} T, J {:.2f} A/mm^2, P {:.1f} W)\n",
                 d.r / common::units::mm, d.g / common::units::mm, d.r_m / common::units::mm, d.var.B_g, d.var.J / common::units::A_per_mm2, d.P);
      fmt::print("  rounded:  r = {:.0f}, g = {:.0f}, r_m = {:.0f}, l_m = {:.0f}, l = {:.0f} mm, J = {:.1f} A/mm^2 "
                 "-> F = {:.2f} N, P = {:.1f} W (forward circuit)\n",
                 g.r / common::units::mm, g.g / common::units::mm, g.r_m / common::units::mm, g.l_m / common::units::mm, g.l / common::units::mm,
                 g.J / common::units::A_per_mm2, res.rounded.at_required_J.F, res.rounded.at_required_J.P);
      fmt::print("  -> {}\n", o->out);
      return 0;
    };
  });
}

}  // namespace vca::app
