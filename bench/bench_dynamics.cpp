// Timed driver for the time-domain model (issue 7): the paper's 2 s closed-loop 50 mm step with
// all subsystems (targets < 50 ms) and a 600 s thermal soak of repeated 50 mm steps, period 4 s
// (target < 2 s). Usage: bench_dynamics [table.csv or maps.csv] (default: a synthetic 1 mm table like a
// sweep's). Prints wall and CPU time (best of N) and integrator statistics.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <string>

#include <vca/dynamics/simulate.hpp>
#include <vca/dynamics/tables.hpp>

#include "bench_args.hpp"

using namespace vca::dynamics;

namespace {
ActuatorTables synthetic() {
  std::vector<double> x, K, L;
  for (int i = 0; i <= 65; ++i) {
    const double u = (i - 32.5) / 32.5;
    x.push_back(i * 1e-3), K.push_back(5.77 * (1 - 0.2 * u * u)), L.push_back(10e-3 + 5e-3 * i / 65.0);
  }
  return ActuatorTables::from_columns("synthetic", x, K, L);
}

void run(const char* name, const DynamicsParams& p, const ActuatorTables& t, int reps) {
  double best_wall = 1e9, best_cpu = 1e9;
  SimResult r;
  for (int i = 0; i < reps; ++i) {
    const auto w0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    r = simulate(p, t);
    best_cpu = std::min(best_cpu, double(std::clock() - c0) / CLOCKS_PER_SEC);
    best_wall = std::min(best_wall, std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count());
  }
  std::printf("%-34s rtol %.0e: wall %8.1f ms  cpu %8.1f ms  (best of %d)  steps %ld  rejected %ld  "
              "rhs %ld  final T %.2f C\n",
              name, p.sim.rtol, best_wall * 1e3, best_cpu * 1e3, reps, r.stats.steps, r.stats.rejected,
              r.stats.rhs_evals, r.final_state[idx::T] - 273.15);
}
}  // namespace

int main(int argc, char** argv) {
  const vca::bench::Args args(argc, argv, "bench_dynamics [table.csv]   (default: a synthetic 1 mm table)");
  args.at_most(1);
  if (args.has(1) && args.str(1).starts_with("-")) args.fail("unknown option '{}'", args.str(1));
  // A table.csv or a maps.csv (the psi(x, i)/F(x, i) model, issue 15), recognised by its columns.
  const ActuatorTables t = args.has(1) ? read_actuator_tables(args.str(1)) : synthetic();
  for (double rtol : {1e-6, 1e-5}) {
    DynamicsParams step = DynamicsParams::paper_defaults();
    step.sim.rtol = rtol;
    run("2 s closed-loop 50 mm step", step, t, 10);
    DynamicsParams soak = step;
    soak.input.kind = SignalKind::Steps;
    soak.input.initial = 0.0;
    soak.input.amplitude = 50e-3;
    soak.input.period = 4.0;
    soak.sim.duration = 600.0;
    soak.sim.output_every = 100;
    run("600 s soak, 0<->50 mm every 2 s", soak, t, 2);
  }
  return 0;
}
