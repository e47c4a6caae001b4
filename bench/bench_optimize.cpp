// NSGA-II benchmark (issue 6; docs/performance.md, "NSGA-II (issue 6)"). A plain timed driver:
//   ./build/bench/bench_optimize            (all parts, ~1 min on 2 cores)
//   ./build/bench/bench_optimize quick      (paper settings only, 5 seeds)
// 1. The paper's settings (population 1000, crossover fraction 0.75, function tolerance 1e-5,
//    Table 1 ranges, working point from the N42 line) to convergence, 5 seeds: wall time,
//    generations, evaluations, HV relative to the exact front (T5.29), evaluations to 99.9 % of
//    the final HV.
// 2. The same run continued to 3000 generations (tolerance 0): where the HV levels off.
// 3. Threads: 1 vs 2 evaluation threads, same seed: identical result, time.
// 4. Kernels: non-dominated sort of 2000 points (3 objectives), 3-D HV of 1000 points.
// 5. Cross-check against pagmo 2 nsga2 on ZDT1-3 (same operators and settings, 10 seeds).
// 6. Front polishing (T5.39) after 1.: HV relative to the exact front, solves, evaluations, wall
//    time with 1 and 2 threads (identical results).
// 7. pagmo 2 nsga2 on the CVCA problem itself (it refuses constraints: the violation is added to
//    every objective as a static penalty), the paper's population, 300 and 1000 generations.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <numeric>
#include <string>

#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problems/zdt.hpp>

#include <vca/design/cvca_front.hpp>
#include <vca/design/cvca_problem.hpp>
#include <vca/design/front_polish.hpp>
#include <vca/design/hypervolume.hpp>
#include <vca/design/nondominated.hpp>
#include <vca/design/nsga2.hpp>
#include <vca/design/rng.hpp>
#include <vca/design/test_problems.hpp>

#include "bench_args.hpp"

using namespace vca::design;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

CircuitSpec paper_spec() {
  CircuitSpec s;
  const auto wp = max_energy_point(MagnetLine{1.3, 1.0833});
  s.H_m = wp.H_m;
  s.B_m = wp.B_m;
  return s;
}

Nsga2Options paper_options(std::uint64_t seed) {
  Nsga2Options o;  // population 1000, crossover 0.75, tolerance 1e-5, W = 100
  o.seed = seed;
  o.hv_reference = {50e-3, 50e-3, 50e-3};
  o.threads = 1;
  return o;
}

void paper_runs(int seeds) {
  const CvcaProblem p(paper_spec(), CvcaBounds{});
  const double exact = hypervolume(cvca_reference_front(p.spec(), p.bounds(), p.limits(), 20000), {50e-3, 50e-3, 50e-3});
  std::printf("\n1. paper settings to convergence (exact front HV %.6g mm^3)\n", exact / 1e-9);
  std::printf("%6s %8s %6s %9s %10s %12s %10s\n", "seed", "wall_s", "gens", "evals", "HV/exact", "evals_99.9%", "gens_99.9%");
  for (int seed = 1; seed <= seeds; ++seed) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = run_nsga2(p, paper_options(static_cast<std::uint64_t>(seed)));
    const double t = seconds_since(t0);
    const double fin = r.hv_history.back();
    std::size_t k = 0;
    while (r.hv_history[k] < 0.999 * fin) ++k;
    std::printf("%6d %8.3f %6zu %9zu %10.4f %12zu %10zu\n", seed, t, r.generations, r.evaluations, fin / exact,
                r.evaluations_history[k], k);
  }
}

void long_run() {
  const CvcaProblem p(paper_spec(), CvcaBounds{});
  const double exact = hypervolume(cvca_reference_front(p.spec(), p.bounds(), p.limits(), 20000), {50e-3, 50e-3, 50e-3});
  auto o = paper_options(1);
  o.function_tolerance = 0;
  o.max_generations = 3000;
  const auto t0 = std::chrono::steady_clock::now();
  const auto r = run_nsga2(p, o);
  const double t = seconds_since(t0);
  std::printf("\n2. 3000 generations, seed 1: %.2f s (%.2f ms per generation)\n", t, 1e3 * t / 3000);
  for (std::size_t g : {100u, 300u, 1000u, 1371u, 2000u, 3000u})
    std::printf("   generation %4zu: HV/exact %.4f\n", g, r.hv_history[g] / exact);
  const double fin = r.hv_history.back();
  std::size_t k = 0;
  while (r.hv_history[k] < 0.999 * fin) ++k;
  std::printf("   99.9 %% of the final HV at generation %zu (%zu evaluations)\n", k, r.evaluations_history[k]);
}

void threads() {
  const CvcaProblem p(paper_spec(), CvcaBounds{});
  std::printf("\n3. evaluation threads (seed 1, to convergence)\n");
  Nsga2Result ref;
  for (unsigned th : {1u, 2u}) {
    auto o = paper_options(1);
    o.threads = th;
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = run_nsga2(p, o);
    const double t = seconds_since(t0);
    if (th == 1) ref = r;
    std::printf("   threads %u: %.3f s, %zu generations, identical to 1 thread: %s\n", th, t, r.generations,
                r.x == ref.x && r.f == ref.f && r.hv_history == ref.hv_history ? "yes" : "NO");
  }
}

void kernels() {
  Rng rng(1);
  std::vector<double> f(2000 * 3);
  for (double& x : f) x = rng.uniform();
  const int reps = 200;
  auto t0 = std::chrono::steady_clock::now();
  std::size_t nf = 0;
  for (int i = 0; i < reps; ++i) nf += nondominated_fronts(f, 3).size();
  std::printf("\n4. kernels\n   non-dominated sort, 2000 random points, 3 objectives: %.3f ms (%zu fronts)\n",
              1e3 * seconds_since(t0) / reps, nf / reps);
  // 1000 points on the sphere octant (all non-dominated): the CVCA front's worst case.
  std::vector<double> s;
  for (int i = 0; i < 1000; ++i) {
    double a = rng.uniform() * 1.5707963, b = rng.uniform() * 1.5707963;
    s.insert(s.end(), {std::cos(a) * std::cos(b), std::sin(a) * std::cos(b), std::sin(b)});
  }
  t0 = std::chrono::steady_clock::now();
  std::size_t n1 = 0;
  for (int i = 0; i < reps; ++i) n1 += nondominated_fronts(s, 3).size();
  std::printf("   non-dominated sort, 1000 mutually non-dominated points: %.3f ms (%zu front)\n",
              1e3 * seconds_since(t0) / reps, n1 / reps);
  t0 = std::chrono::steady_clock::now();
  double hv = 0;
  for (int i = 0; i < reps; ++i) hv += hypervolume(s, {1.1, 1.1, 1.1});
  std::printf("   hypervolume of those 1000 points: %.3f ms (HV %.6f)\n", 1e3 * seconds_since(t0) / reps, hv / reps);
}

void pagmo_cross_check() {
  std::printf("\n5. cross-check with pagmo 2 nsga2 on ZDT (pop 100, 250 generations, p_c 0.9, eta_c 20, "
              "p_m 1/30, eta_m 20; mean of 10 seeds; HV ref (1.1, 1.1))\n");
  for (int which = 1; which <= 3; ++which) {
    double mine = 0, theirs = 0, t_mine = 0, t_theirs = 0;
    const int R = 10;
    for (int seed = 1; seed <= R; ++seed) {
      auto t0 = std::chrono::steady_clock::now();
      pagmo::population pop{pagmo::problem{pagmo::zdt(static_cast<unsigned>(which), 30)}, 100, static_cast<unsigned>(seed)};
      pop = pagmo::algorithm{pagmo::nsga2(250, 0.9, 20., 1. / 30, 20., static_cast<unsigned>(seed))}.evolve(pop);
      t_theirs += seconds_since(t0);
      std::vector<double> f;
      for (const auto& v : pop.get_f()) f.insert(f.end(), {v[0], v[1]});
      theirs += hypervolume(f, {1.1, 1.1});
      Nsga2Options o;
      o.population = 100;
      o.max_generations = 250;
      o.crossover_fraction = 0.9;
      o.mutation_probability = 1.0 / 30;
      o.function_tolerance = 0;
      o.hv_reference = {1.1, 1.1};
      o.seed = static_cast<std::uint64_t>(seed);
      o.threads = 1;
      t0 = std::chrono::steady_clock::now();
      mine += run_nsga2(Zdt(which), o).hv_history.back();
      t_mine += seconds_since(t0);
    }
    const double exact = hypervolume(zdt_reference_front(which, 200001), {1.1, 1.1});
    std::printf("   ZDT%d: HV/optimum vca %.4f (%.3f s per run), pagmo %.4f (%.3f s per run)\n", which,
                mine / R / exact, t_mine / R, theirs / R / exact, t_theirs / R);
  }
}


void polish_runs(int seeds) {
  const CvcaProblem p(paper_spec(), CvcaBounds{});
  const double exact = hypervolume(cvca_reference_front(p.spec(), p.bounds(), p.limits(), 20000), {50e-3, 50e-3, 50e-3});
  std::printf("\n6. front polishing after 1. (COBYLA, 400 evaluations per solve)\n");
  std::printf("%6s %10s %10s %8s %8s %8s %12s %10s %10s %9s\n", "seed", "nsga_s", "HV_nsga", "HV_pol", "points",
              "solves", "evaluations", "pol_1th_s", "pol_2th_s", "same");
  for (int seed = 1; seed <= seeds; ++seed) {
    auto t0 = std::chrono::steady_clock::now();
    const auto r = run_nsga2(p, paper_options(static_cast<std::uint64_t>(seed)));
    const double tn = seconds_since(t0);
    FrontPolishOptions po;
    po.threads = 1;
    t0 = std::chrono::steady_clock::now();
    const auto a = polish_front(p, r, r.front, po);
    const double t1 = seconds_since(t0);
    po.threads = 2;
    t0 = std::chrono::steady_clock::now();
    const auto b = polish_front(p, r, r.front, po);
    const double t2 = seconds_since(t0);
    std::printf("%6d %10.3f %10.5f %8.5f %8zu %8zu %12zu %10.3f %10.3f %9s\n", seed, tn, r.hv_history.back() / exact,
                hypervolume(a.f, {50e-3, 50e-3, 50e-3}) / exact, a.f.size() / 3, a.solves, a.evaluations, t1, t2,
                a.x == b.x && a.f == b.f ? "yes" : "NO");
  }
}

// pagmo's nsga2 takes unconstrained problems only: the CVCA problem with its violation v (T5.19)
// added to every objective, f_k + 10 v [m] (v is normalised; 10 m dwarfs any feasible f).
struct PenalisedCvca {
  const CvcaProblem* p = nullptr;
  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    double f[3], g[6];
    const double v = std::max(0.0, p->evaluate_constraints(x.data(), f, g));
    return {f[0] + 10 * v, f[1] + 10 * v, f[2] + 10 * v};
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const { return {p->lower(), p->upper()}; }
  pagmo::vector_double::size_type get_nobj() const { return 3; }
};

void pagmo_cvca() {
  const CvcaProblem p(paper_spec(), CvcaBounds{});
  const double exact = hypervolume(cvca_reference_front(p.spec(), p.bounds(), p.limits(), 20000), {50e-3, 50e-3, 50e-3});
  std::printf("\n7. pagmo 2 nsga2 on the CVCA problem (static penalty, pop 1000, p_c 0.75, eta 20/20, p_m 1/4)\n");
  for (unsigned gens : {300u, 1000u}) {
    const auto t0 = std::chrono::steady_clock::now();
    pagmo::population pop{pagmo::problem{PenalisedCvca{&p}}, 1000, 1u};
    pop = pagmo::algorithm{pagmo::nsga2(gens, 0.75, 20., 0.25, 20., 1u)}.evolve(pop);
    const double t = seconds_since(t0);
    std::vector<double> f;
    for (std::size_t i = 0; i < pop.size(); ++i) {
      double fi[3], g[6];
      if (p.evaluate_constraints(pop.get_x()[i].data(), fi, g) <= 1e-6) f.insert(f.end(), {fi[0], fi[1], fi[2]});
    }
    std::printf("   %4u generations: %.2f s, HV/exact %.4f (%zu feasible members)\n", gens, t,
                hypervolume(f, {50e-3, 50e-3, 50e-3}) / exact, f.size() / 3);
  }
}
}  // namespace

int main(int argc, char** argv) {
  const vca::bench::Args args(argc, argv, "bench_optimize [quick]   (quick: the paper's settings only, 5 seeds)");
  args.at_most(1);
  if (args.has(1) && args.str(1) != "quick") args.fail("unknown argument '{}'", args.str(1));
  const bool quick = args.has(1);
  paper_runs(5);
  polish_runs(5);
  if (quick) return 0;
  long_run();
  threads();
  kernels();
  pagmo_cross_check();
  pagmo_cvca();
  return 0;
}
