// vca refine CASE [--candidate SPEC] [-o DIR]: FEA in the loop of the design (issue 17):
// space mapping of the analytic circuit when the start misses the force, stator sizing by FEA
// with COBYLA, the final design verified (docs/theory.md 5.9).
#include "commands.hpp"

#include <cmath>

#include <fmt/format.h>

#include <vca/casefile/case.hpp>
#include <vca/common/error.hpp>
#include <vca/common/output_dir.hpp>
#include <vca/common/units.hpp>

#include "refine_stage.hpp"

namespace vca::app {

void register_refine(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand(
      "refine", "FEA-in-the-loop design: space mapping of the circuit, stator sizing by FEA (COBYLA), final "
                "verification (refine.json, cvca.toml, refine_history.png, refine_front.png)");
  struct Opts {
    std::string case_file;
    std::string candidate = "case";
    std::string out = "out/refine";
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("CASE", o->case_file, "Case file (TOML); [refine] sets the loop (docs/case-format.md)")->required();
  cmd->add_option("--candidate", o->candidate,
                  "Start design: case (its own [cvca]) | pareto.csv (its selected row) | pareto.csv:ROW (0-based)")
      ->capture_default_str();
  cmd->add_option("-o,--out", o->out, "Output directory")->capture_default_str();
  cmd->callback([o, &action] {
    action = [o] {
      const casefile::Case c = casefile::load_case(o->case_file);
      common::OutputDir out(o->out);
      const design::RefineResult r = run_refine_stage(c, o->candidate, out, "");
      out.commit();
      const auto& v = r.final_verdict;
      if (r.mapping)
        fmt::print("refine: space mapping {} ({})\n", r.mapping->converged ? "converged" : "did not converge",
                   r.mapping->reason);
      if (r.stator)
        fmt::print("refine: stator x1, x2, x3 = {:.2f}, {:.2f}, {:.2f} mm, iron {:.0f} -> {:.0f} mm^3 ({} FEA evaluations, {})\n",
                   r.stator->best.geometry.cvca.x1 / common::units::mm, r.stator->best.geometry.cvca.x2 / common::units::mm,
                   r.stator->best.geometry.cvca.x3 / common::units::mm, r.stator->V_start / common::units::mm3,
                   r.stator->V_best / common::units::mm3, r.stator->fea_evaluations,
                   r.stator->feasible ? "feasible" : "NO feasible stator found");
      fmt::print("refine: final design {}{} ({} FEA evaluations, {:.1f} s) -> {}\n", v.pass ? "PASS" : "FAIL",
                 v.pass ? fmt::format(": F >= {:.2f} N over the stroke", v.F_min) : ": " + v.details.front(),
                 r.fea_evaluations, r.wall_s, o->out);
      return v.status == "failed" ? common::exit_solver_error : common::exit_ok;
    };
  });
}

}  // namespace vca::app
