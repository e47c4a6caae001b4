// vca tolerance CASE [--samples N] [--seed S] [--positions N] [--threads N] [-o DIR]: tolerance
// analysis of the case's [cvca] design (issue 18, docs/theory.md 7): Latin-hypercube samples of
// its [tolerance] section, a screening sweep per sample (the verification of `vca verify`),
// tolerance.csv, tolerance.json, histograms.png, tornado.png.
#include "commands.hpp"

#include <chrono>
#include <optional>

#include <fmt/format.h>

#include <vca/casefile/case.hpp>
#include <vca/common/error.hpp>
#include <vca/common/item_runner.hpp>
#include <vca/common/log.hpp>
#include <vca/common/output_dir.hpp>
#include <vca/common/parallel.hpp>
#include <vca/common/progress.hpp>
#include <vca/design/verify.hpp>
#include <vca/uncertainty/tolerance.hpp>

namespace vca::app {

namespace {

struct ToleranceRequest {
  std::string case_file;
  std::string out = "out/tolerance";
  std::optional<long long> samples, seed, positions;
  unsigned threads = 0;
};

/// The study of the request: [tolerance] with the command line's samples, seed and positions.
uncertainty::ToleranceSpec tolerance_spec(const casefile::Case& c, const ToleranceRequest& rq) {
  if (!c.model.cvca)
    throw common::InputError(c.file.string(), "cvca", 0, "vca tolerance analyses a [cvca] design: the case has none");
  if (!c.tolerance)
    throw common::InputError(c.file.string(), "tolerance", 0,
                             "the case has no [tolerance] section (docs/case-format.md, \"[tolerance]\")");
  uncertainty::ToleranceSpec spec = *c.tolerance;
  if (rq.samples) {
    if (*rq.samples < 1 || *rq.samples > static_cast<long long>(uncertainty::max_samples))
      throw common::InputError("", "--samples", 0, fmt::format("{} samples: give 1..{}", *rq.samples, uncertainty::max_samples));
    spec.samples = static_cast<std::size_t>(*rq.samples);
  }
  if (rq.seed) {
    if (*rq.seed < 0) throw common::InputError("", "--seed", 0, "must not be negative");
    spec.seed = static_cast<std::uint64_t>(*rq.seed);
  }
  if (rq.positions) {
    if (*rq.positions < 2 || *rq.positions > 2000)
      throw common::InputError("", "--positions", 0, fmt::format("{} screening positions: give 2..2000", *rq.positions));
    spec.positions = static_cast<std::size_t>(*rq.positions);
  }
  return spec;
}

int run_tolerance(const ToleranceRequest& rq) {
  const auto t0 = std::chrono::steady_clock::now();
  const casefile::Case c = casefile::load_case(rq.case_file);
  const uncertainty::ToleranceSpec spec = tolerance_spec(c, rq);
  const design::DesignSettings s = casefile::design_settings(c);
  design::VerifyOptions o = casefile::verify_options(c);
  o.positions = spec.positions;
  o.threads = rq.threads;
  // Bounded cost: the estimate is made and checked before anything is planned or swept.
  const double cpu_s = uncertainty::estimate_cpu_s(*c.model.cvca, spec, o);
  const unsigned threads = rq.threads ? rq.threads : common::default_thread_count();
  if (cpu_s > uncertainty::max_cpu_s)
    throw common::InputError(c.file.string(), rq.samples ? "--samples" : "tolerance.samples", 0,
                             fmt::format("{} samples x {} positions are estimated at {:.3g} CPU hours, above the limit "
                                         "of {:.3g}: take fewer samples or positions",
                                         spec.samples, spec.positions, cpu_s / 3600, uncertainty::max_cpu_s / 3600));
  const uncertainty::ToleranceStudy study = uncertainty::plan_tolerance(s, *c.model.cvca, o.materials, spec, c.file.string());
  const int ranks = common::item_runner().ranks();
  common::log::info("tolerance: {} samples + nominal x {} positions, estimated {:.0f} CPU s ({})", spec.samples,
                    spec.positions, cpu_s,
                    ranks > 1 ? fmt::format("over {} MPI ranks", ranks)
                              : fmt::format("{:.0f} s on {} threads", cpu_s / threads, threads));

  common::Progress bar(fmt::format("tolerance {} samples x {} positions", spec.samples, spec.positions),
                       study.candidates.size());
  const std::vector<design::CandidateVerdict> verdicts =
      design::verify_candidates(s, study.candidates, o, [&](std::size_t) { bar.tick(); });
  bar.done();
  if (!common::item_runner().root()) return common::exit_ok;  // an MPI worker rank: rank 0 writes
  const uncertainty::ToleranceAnalysis a = uncertainty::analyse(study, verdicts);

  common::OutputDir out(rq.out);
  out.write_text("tolerance.csv", uncertainty::tolerance_csv_text(study, verdicts));
  uncertainty::ToleranceSummaryInput in;
  in.case_name = c.name();
  in.study = &study;
  in.verdicts = &verdicts;
  in.analysis = &a;
  in.options = &o;
  in.estimated_cpu_s = cpu_s;
  in.threads = threads;
  in.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.write_text("tolerance.json", uncertainty::tolerance_json_text(in));
  auto png = [&](const std::string& name, const std::vector<unsigned char>& bytes) {
    out.write(name, [&](std::ostream& os) {
      os.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    });
  };
  png("histograms.png", uncertainty::histograms_png(a, study, verdicts, o.F_required));
  png("tornado.png", uncertainty::tornado_png(a, study));
  out.commit();

  const auto& F = a.output("F_min_N");
  std::string most = F.ranking.empty() ? fmt::format("(needs {} samples)", spec.tolerances.size() + 2) : "";
  for (std::size_t k = 0; k < F.ranking.size() && k < 3; ++k)
    most += fmt::format("{}{} (SRC {:+.2f})", k ? ", " : "", uncertainty::info(spec.tolerances[F.ranking[k]].parameter).name,
                        F.src[F.ranking[k]]);
  fmt::print("tolerance: yield {:.1f} % ({} of {} samples pass; 95 % interval {:.1f}-{:.1f} %), {} not solved\n",
             100 * a.yield, a.pass, a.samples, 100 * a.yield_lo, 100 * a.yield_hi, a.samples - a.verified);
  fmt::print("tolerance: F_min p5 / p50 / p95 = {:.2f} / {:.2f} / {:.2f} N (nominal {:.2f} N); most influential: {} -> {}\n",
             F.quantiles[1], F.quantiles[3], F.quantiles[5], F.nominal, most, rq.out);
  return a.verified == 0 ? common::exit_solver_error : common::exit_ok;
}

}  // namespace

void register_tolerance(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand(
      "tolerance", "Tolerance analysis of the case's design: Latin-hypercube samples of [tolerance], a screening "
                   "sweep per sample (tolerance.csv, tolerance.json, histograms.png, tornado.png)");
  auto rq = std::make_shared<ToleranceRequest>();
  cmd->add_option("CASE", rq->case_file, "Case file (TOML) with [cvca] and [tolerance]")->required();
  cmd->add_option("--samples", rq->samples, "Samples (default: [tolerance] samples, 64)");
  cmd->add_option("--seed", rq->seed, "Seed of the Latin hypercube (default: [tolerance] seed, 1)");
  cmd->add_option("--positions", rq->positions, "Screening positions per sample (default: [tolerance] positions, 14)");
  cmd->add_option("--threads", rq->threads, "Samples verified in parallel (default: VCA_THREADS or the cores)");
  cmd->add_option("-o,--out", rq->out, "Output directory")->capture_default_str();
  cmd->callback([rq, &action] { action = [rq] { return run_tolerance(*rq); }; });
}

}  // namespace vca::app
