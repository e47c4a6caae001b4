// Timed driver for `vca verify` (issue 12): K candidates spread along the paper case's NSGA-II
// front, each swept at P screening positions, on T threads; the cost per candidate split into
// meshing, solving and evaluation (thread-seconds from each screening sweep).
//   ./build/bench/bench_verify [K = 50] [P = 14] [T = 0: all cores]
#include <chrono>
#include <cstdio>
#include <string>

#include <vca/casefile/case.hpp>
#include <vca/design/optimize.hpp>
#include <vca/design/pareto_csv.hpp>
#include <vca/design/verify.hpp>

#include "bench_args.hpp"

using namespace vca;

int main(int argc, char** argv) {
  const bench::Args args(argc, argv, "bench_verify [candidates >= 1] [positions >= 2] [threads, 0 = all cores]");
  args.at_most(3);
  const std::size_t K = args.has(1) ? static_cast<std::size_t>(args.integer(1, 1)) : 50;
  const std::size_t P = args.has(2) ? static_cast<std::size_t>(args.integer(2, 2)) : 14;
  const unsigned T = args.has(3) ? static_cast<unsigned>(args.integer(3, 0)) : 0;
  const casefile::Case c = casefile::load_case(std::string(VCA_SOURCE_DIR) + "/cases/paper_cvca.toml");
  const design::DesignSettings s = casefile::design_settings(c);
  const auto opt = design::run_optimize(s);
  const std::string csv = design::pareto_csv_text(opt);
  const std::string file = "/tmp/bench_verify_pareto.csv";
  if (FILE* f = std::fopen(file.c_str(), "w")) {
    std::fputs(csv.c_str(), f);
    std::fclose(f);
  }
  const auto rows = design::read_pareto_csv(file);
  const auto cands = design::pareto_candidates(s, rows, "spread:" + std::to_string(K));
  design::VerifyOptions o = casefile::verify_options(c);
  o.positions = P;
  o.threads = T;
  o.progress = false;
  o.keep_sweeps = true;
  const auto t0 = std::chrono::steady_clock::now();
  const auto vs = design::verify_candidates(s, cands, o);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  double mesh = 0, solve = 0, eval = 0, cand = 0;
  std::size_t pass = 0, dofs = 0;
  for (const auto& v : vs) {
    pass += v.pass ? 1 : 0;
    cand += v.wall_s;
    if (!v.sweep) continue;
    const auto& t = v.sweep->timings;
    mesh += t.mesh;
    solve += t.setup + t.magnet_solve + t.solve;
    eval += t.stress + t.inductance + t.saturation;
    dofs += v.sweep->dofs;
  }
  const double n = static_cast<double>(vs.size());
  std::printf("bench_verify: %zu candidates x %zu positions, %zu pass, wall %.2f s (%.3f s per candidate, "
              "%.0f unknowns on average)\n", vs.size(), P, pass, wall, cand / n, static_cast<double>(dofs) / n);
  std::printf("  per candidate [s]: mesh %.3f, solve (setup + magnet + positions) %.3f, evaluation "
              "(stress, L, saturation) %.3f\n", mesh / n, solve / n, eval / n);
  return 0;
}
