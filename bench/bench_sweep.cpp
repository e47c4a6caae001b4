// Timed driver of the K(x)/L(x) sweep (issue 4; docs/performance.md "Sweep (issue 4)"): the full
// 131-position sweep of cases/paper_cvca.toml with every column, default mesh, repeated; prints
// wall time, the per-position split and the cost of each post-processing step on one solution.
// Usage: ./build/bench/bench_sweep [repeats] [threads]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <sys/resource.h>

#include <vca/casefile/case.hpp>
#include <vca/postproc/evaluate.hpp>
#include <vca/postproc/force.hpp>
#include <vca/postproc/sweep.hpp>
#include <vca/solver/blas_info.hpp>

#include "bench_args.hpp"

using namespace vca;
using Clock = std::chrono::steady_clock;

int main(int argc, char** argv) {
  const bench::Args args(argc, argv, "bench_sweep [repeats >= 1] [threads, 0 = all cores]");
  args.at_most(2);
  const int repeats = args.has(1) ? static_cast<int>(args.integer(1, 1)) : 3;
  const unsigned threads = args.has(2) ? static_cast<unsigned>(args.integer(2, 0)) : 0;
  const casefile::Case c = casefile::load_case(std::string(VCA_SOURCE_DIR) + "/cases/paper_cvca.toml");
  std::vector<double> walls;
  postproc::SweepResult last;
  for (int k = 0; k < repeats; ++k) {
    postproc::SweepOptions so = casefile::sweep_options(c);
    so.progress = false;
    so.threads = threads;
    last = postproc::run_sweep(c.model, so);
    walls.push_back(last.timings.wall);
    std::printf("run %d: %.3f s wall (%zu positions, %u threads)\n", k + 1, last.timings.wall, last.rows.size(),
                last.threads);
    std::fflush(stdout);
  }
  std::sort(walls.begin(), walls.end());
  const auto& T = last.timings;
  const double n = static_cast<double>(last.rows.size());
  double its = 0;
  for (const auto& r : last.rows) its += r.newton_iterations;
  std::printf("\nmesh: %zu triangles, %zu nodes, %zu unknowns (P%d), %s, %s\n", last.mesh->num_triangles(),
              last.mesh->nodes.size(), last.dofs, last.mesh->order, last.linear_solver.c_str(),
              solver::blas_description().c_str());
  std::printf("wall: min %.3f s, median %.3f s over %d runs\n", walls.front(), walls[walls.size() / 2], repeats);
  std::printf("once: mesh %.1f ms, solver setup %.1f ms (all solver objects), zero-current solve %.1f ms\n",
              1e3 * T.mesh, 1e3 * T.setup, 1e3 * T.magnet_solve);
  std::printf("per position (thread time, last run): Newton %.2f iterations; solve %.2f ms (assembly %.2f, "
              "factorisation %.2f, triangular %.2f), stress %.2f ms, L_inc + L_app %.2f ms, saturation %.2f ms\n",
              its / n, 1e3 * T.solve / n, 1e3 * T.assembly / n, 1e3 * T.factorization / n, 1e3 * T.triangular / n,
              1e3 * T.stress / n, 1e3 * T.inductance / n, 1e3 * T.saturation / n);
  if (last.error_estimate) {
    // (T3.17) The mesh pair of [sweep] error_estimate (not in wall: timed on its own).
    const postproc::SweepErrorEstimate& e = *last.error_estimate;
    std::printf("error estimate: %.3f s (%.0f %% of the sweep's wall), %zu positions on %zu unknowns;", e.wall,
                100 * e.wall / last.timings.wall, e.x.size(), e.dofs_fine);
    for (const auto& q : e.quantities) std::printf(" %s %.2e", q.name.c_str(), q.max_rel);
    std::printf("\n");
  }
  struct rusage ru {};
  getrusage(RUSAGE_SELF, &ru);
  std::printf("peak resident memory: %.1f MB\n", static_cast<double>(ru.ru_maxrss) / 1024.0);
  return 0;
}
