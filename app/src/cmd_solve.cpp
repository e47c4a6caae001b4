// vca solve CASE [--x MM] [-o DIR]: solve the nonlinear magnetostatic problem at coil position x
// as the sweep poses it (postproc::solve_at: the sweep's mesh, issue 11.3), evaluate it (force,
// psi, inductances, the saturation verdict) and write solution.vtu and solve.json.
#include "commands.hpp"

#include <vca/common/log.hpp>
#include <vca/common/output_dir.hpp>
#include <vca/common/units.hpp>
#include <vca/casefile/case.hpp>
#include <vca/solver/newton.hpp>

#include <fmt/format.h>

#include "solve_report.hpp"

namespace vca::app {

void register_solve(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("solve", "Solve the magnetostatic problem of a case: solution.vtu, solve.json");
  struct Opts {
    std::string case_file;
    std::string out = "out/solve";
    std::optional<double> x_mm;
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("CASE", o->case_file, "Case file (TOML)")->required();
  cmd->add_option("--x", o->x_mm, "Coil position [mm] (default: the case's x_mm)");
  cmd->add_option("-o,--out", o->out, "Output directory")->capture_default_str();
  cmd->callback([o, &action] {
    action = [o] {
      const casefile::Case c = casefile::load_case(o->case_file);
      const double x = o->x_mm ? *o->x_mm * common::units::mm : c.default_x();
      if (o->x_mm) c.model.check_position(x, "--x");  // as the case's x_mm: finite, in the stroke
      const SolveRun run = run_solve(c, x);
      common::log::debug("newton:\n{}", solver::format_history(run.solution.history));
      common::OutputDir out(o->out);
      write_solve_outputs(out, "", c, run);
      out.commit();
      const auto& s = run.solution;
      fmt::print("solve: {} unknowns (P{}), {} Newton iterations, residual {:.2e}, W = {:.6g} J, W' = {:.6g} J, "
                 "F = {:.6g} N, B_max iron {:.3f} T (pointwise), {}, {:.3f} s -> {}\n",
                 s.dofs, s.order, s.newton_iterations, s.final_residual, s.energy_J, s.coenergy_J, run.at.row.F_lorentz,
                 s.B_max_iron_T, saturation_verdict_text(run.at.row.sat), run.solve_seconds, o->out);
      return 0;
    };
  });
}

}  // namespace vca::app
