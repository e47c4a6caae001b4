// vca verify CASE [--pareto FILE.csv] [--rows SPEC] [--positions N] [--currents A,...] [--threads N]
//            [--keep] [-o DIR]: FEA verification of design candidates (issue 12).
#include "commands.hpp"

#include <optional>

#include <fmt/format.h>

#include <vca/casefile/case.hpp>
#include <vca/common/error.hpp>
#include <vca/common/item_runner.hpp>
#include <vca/common/output_dir.hpp>
#include <vca/common/units.hpp>

#include "parse_options.hpp"
#include "verify_stage.hpp"

namespace vca::app {

void register_verify(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand(
      "verify", "FEA verification of design candidates: screening sweep per candidate, PASS/FAIL with reasons "
                "(verification.csv, verify.json, verified_front.png)");
  struct Opts {
    std::string case_file;
    std::string out = "out/verify";
    VerifyRequest rq;
    std::optional<std::string> currents;
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("CASE", o->case_file, "Case file (TOML); without --pareto its own [cvca] design is verified")->required();
  cmd->add_option("--pareto", o->rq.pareto, "pareto.csv written by vca optimize: its rows are the candidates");
  cmd->add_option("--rows", o->rq.rows, "Rows of --pareto: all | selected | 3,17,42 (0-based) | spread:K")
      ->capture_default_str();
  cmd->add_option("--positions", o->rq.positions, "Screening positions over the stroke (both ends included)")
      ->capture_default_str();
  cmd->add_option("--currents", o->currents, "Currents per turn [A], comma-separated (default: each candidate's rated current)");
  cmd->add_option("--threads", o->rq.threads, "Candidates verified in parallel (default: VCA_THREADS or the cores)");
  cmd->add_flag("--keep", o->rq.keep, "Also write candidates/<index>/table.csv and sweep.json");
  cmd->add_option("-o,--out", o->out, "Output directory")->capture_default_str();
  cmd->callback([o, &action] {
    action = [o] {
      const casefile::Case c = casefile::load_case(o->case_file);
      if (o->currents) o->rq.currents = parse_number_list(*o->currents, "--currents");
      // Under MPI only rank 0 writes (and stages: a lost worker leaves no staging directory).
      if (!common::item_runner().root()) {
        compute_verify_stage(c, o->rq);
        return common::exit_ok;
      }
      common::OutputDir out(o->out);
      const VerifyRun run = run_verify_stage(c, o->rq, out, "");
      for (std::size_t k = 0; k < run.candidates.size(); ++k) {
        const auto& v = run.verdicts[k];
        fmt::print("{:>8} {}{}: {}{}\n", run.candidates[k].label, v.pass ? "PASS" : "FAIL",
                   run.candidates[k].selected ? " (selected)" : "",
                   v.pass ? fmt::format("F >= {:.2f} N over the stroke", v.F_min) : v.details.front(),
                   v.reasons.size() > 1 ? fmt::format(" (+{} more)", v.reasons.size() - 1) : "");
      }
      if (run.verified == 0) {
        fmt::print("verify: no candidate could be verified -> {}\n", o->out);
        out.commit();
        return common::exit_solver_error;
      }
      out.commit();
      if (run.recommended)
        fmt::print("verify: {} of {} candidates pass; recommended: {} -> {}\n", run.passed, run.candidates.size(),
                   run.candidates[*run.recommended].label, o->out);
      else
        fmt::print("verify: NO candidate passes ({} verified){} -> {}\n", run.verified,
                   run.closest ? fmt::format("; closest: {} ({})", run.candidates[*run.closest].label,
                                             run.verdicts[*run.closest].details.front())
                               : "",
                   o->out);
      return common::exit_ok;
    };
  });
}

}  // namespace vca::app
