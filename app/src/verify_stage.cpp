#include "verify_stage.hpp"

#include <chrono>
#include <filesystem>

#include <fmt/format.h>

#include <vca/common/error.hpp>
#include <vca/common/item_runner.hpp>
#include <vca/common/log.hpp>
#include <vca/common/parallel.hpp>
#include <vca/common/progress.hpp>
#include <vca/common/units.hpp>
#include <vca/design/pareto_csv.hpp>
#include <vca/postproc/sweep.hpp>

namespace vca::app {

design::VerifyOptions verify_options(const casefile::Case& c, const VerifyRequest& rq) {
  design::VerifyOptions o = casefile::verify_options(c);
  if (rq.positions < 2 || rq.positions > 2000)
    throw common::InputError("", "--positions", 0, fmt::format("{} screening positions: give 2..2000", rq.positions));
  for (double I : rq.currents)
    if (!std::isfinite(I)) throw common::InputError("", "--currents", 0, "currents must be finite numbers");
  o.positions = rq.positions;
  o.currents = rq.currents;
  o.threads = rq.threads;
  o.keep_sweeps = rq.keep;
  return o;
}

VerifyRun compute_verify_stage(const casefile::Case& c, const VerifyRequest& rq) {
  const auto t0 = std::chrono::steady_clock::now();
  const design::DesignSettings s = casefile::design_settings(c);
  const design::VerifyOptions o = verify_options(c, rq);
  VerifyRun run;
  std::vector<design::ParetoCsvRow> front;
  if (!rq.pareto.empty()) {
    front = design::read_pareto_csv(rq.pareto);
    run.candidates = design::pareto_candidates(s, front, rq.rows);
  } else {
    if (!c.model.cvca)
      throw common::InputError(c.file.string(), "cvca", 0,
                       "vca verify checks [cvca] designs: the case has none (give --pareto FILE.csv from vca optimize)");
    if (rq.rows != "all") throw common::InputError("", "--rows", 0, "--rows needs --pareto");
    run.candidates = design::case_candidates(s, *c.model.cvca);
  }
  if (run.candidates.size() > 5000)
    throw common::InputError("", "--rows", 0, fmt::format("{} candidates: verify at most 5000 at once", run.candidates.size()));
  for (const auto& cand : run.candidates)
    for (const auto& w : cand.geometry.warnings) common::log::debug("{}: {}", cand.label, w);

  common::Progress bar(fmt::format("verify {} candidates x {} positions", run.candidates.size(), o.positions),
               run.candidates.size());
  run.verdicts = design::verify_candidates(s, run.candidates, o, [&](std::size_t) { bar.tick(); });
  bar.done();
  if (!common::item_runner().root()) return run;  // an MPI worker rank: only rank 0 has the verdicts
  for (const auto& v : run.verdicts) {
    run.verified += v.status != "failed" ? 1 : 0;
    run.passed += v.pass ? 1 : 0;
  }
  run.recommended = design::recommend(s, run.candidates, run.verdicts);
  if (!run.recommended) run.closest = design::closest_to_passing(run.verdicts);
  run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return run;
}

void write_verify_stage(const casefile::Case& c, const VerifyRequest& rq, const VerifyRun& run,
                        common::OutputDir& out, const std::string& prefix) {
  const design::VerifyOptions o = verify_options(c, rq);
  std::vector<design::ParetoCsvRow> front;
  if (!rq.pareto.empty()) front = design::read_pareto_csv(rq.pareto);
  out.write_text(prefix + "verification.csv", design::verification_csv_text(run.candidates, run.verdicts));
  design::VerifySummaryInput in;
  in.case_name = c.name();
  in.pareto_file = rq.pareto;
  in.rows_spec = rq.pareto.empty() ? "case" : rq.rows;
  in.options = &o;
  in.candidates = &run.candidates;
  in.verdicts = &run.verdicts;
  in.recommended = run.recommended;
  in.closest = run.closest;
  in.threads = rq.threads ? rq.threads : common::default_thread_count();
  in.wall_s = run.wall_s;
  out.write_text(prefix + "verify.json", design::verify_json_text(in));
  if (!front.empty()) {
    const auto png = design::verified_front_png(front, run.candidates, run.verdicts);
    out.write(prefix + "verified_front.png", [&](std::ostream& os) {
      os.write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
    });
  }
  for (std::size_t k = 0; k < run.candidates.size(); ++k) {
    const auto& cand = run.candidates[k];
    const std::string dir = fmt::format("{}candidates/{}/", prefix, cand.index);
    out.write_text(dir + "cvca.toml", fmt::format("# vca verify: {} of {} ({})\n[case]\nname = \"{}_{}\"\n\n{}",
                                                  cand.label, rq.pareto.empty() ? c.file.string() : rq.pareto,
                                                  run.verdicts[k].pass ? "PASS" : "FAIL", c.name(), cand.index,
                                                  design::cvca_toml_text(cand.geometry.cvca)));
    if (rq.keep && run.verdicts[k].sweep)
      postproc::write_sweep_outputs(out, dir, *run.verdicts[k].sweep);
  }
}

VerifyRun run_verify_stage(const casefile::Case& c, const VerifyRequest& rq, common::OutputDir& out, const std::string& prefix) {
  VerifyRun run = compute_verify_stage(c, rq);
  if (common::item_runner().root()) write_verify_stage(c, rq, run, out, prefix);
  return run;
}

}  // namespace vca::app
