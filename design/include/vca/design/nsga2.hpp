#pragma once
// NSGA-II (Deb, Pratap, Agarwal, Meyarivan, IEEE TEVC 6(2), 2002) with Deb's constrained
// domination (Deb, CMAME 186, 2000), simulated binary crossover and polynomial mutation
// (Deb & Agrawal 1995; Deb & Goyal 1996). docs/theory.md section 5, (T5.20)-(T5.27).
//
// Determinism: all random numbers come from one Rng (mt19937_64, own distributions) drawn on the
// calling thread in a fixed order; only the evaluations run in parallel and each writes its own
// slot. A seed therefore gives the same run bit for bit whatever the thread count.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace vca::design {

/// A box-bounded multi-objective minimisation problem with inequality constraints.
class MooProblem {
 public:
  virtual ~MooProblem() = default;
  virtual std::size_t n_var() const = 0;
  virtual std::size_t n_obj() const = 0;
  virtual std::vector<double> lower() const = 0;
  virtual std::vector<double> upper() const = 0;
  /// Write the n_obj objectives of @p x to @p f and return the total constraint violation
  /// (sum of the positive parts of the normalised constraints g_j(x) <= 0; 0 = feasible).
  /// Must be thread-safe (called concurrently for different x). For infeasible x the objectives
  /// may be anything; for feasible x they must be finite.
  virtual double evaluate(const double* x, double* f) const = 0;
  /// The constraints one by one, for local solvers that model each (front_polish.hpp):
  /// n_constraints() values g_j(x), feasible when all are <= 0. Default: one, the total violation
  /// of evaluate(). Returns evaluate()'s violation; writes the objectives to @p f as evaluate().
  virtual std::size_t n_constraints() const { return 1; }
  virtual double evaluate_constraints(const double* x, double* f, double* g) const {
    const double v = evaluate(x, f);
    g[0] = v;
    return v;
  }
};

struct Nsga2Options {
  /// Population size N (the paper's Table 2: 1000). Must be >= 4.
  std::size_t population = 1000;
  /// Probability that a pair of parents is recombined by SBX; otherwise the children are copies
  /// of the parents (then only mutated). The paper's "crossover fraction" (Table 2: 0.75).
  double crossover_fraction = 0.75;
  /// SBX and polynomial-mutation distribution indices. 20 and 20 are Deb et al.'s (2002) values:
  /// children lie close to their parents, which suits real-coded fine convergence.
  double eta_c = 20.0;
  double eta_m = 20.0;
  /// Per-variable mutation probability; < 0 means 1/n_var (Deb et al. 2002).
  double mutation_probability = -1.0;
  /// Upper bound on generations (the run stops earlier when it converges).
  std::size_t max_generations = 5000;
  /// Convergence (T5.27): stop at generation k >= W when |HV_k - HV_{k-W}| <= tol W HV_k,
  /// i.e. the mean relative hypervolume change per generation over the last W generations is
  /// below tol. The paper's Table 2 "function tolerance" 1e-5; W = stall_generations (100, as
  /// MATLAB's gamultiobj MaxStallGenerations).
  double function_tolerance = 1e-5;
  std::size_t stall_generations = 100;
  /// A point is feasible when its violation is <= this (Table 2 "constraint tolerance" 1e-6).
  double constraint_tolerance = 1e-6;
  std::uint64_t seed = 1;
  /// Reference point for the hypervolume (n_obj values). Empty: no hypervolume is computed and
  /// the run lasts max_generations.
  std::vector<double> hv_reference;
  /// Threads for the evaluations (0 = vca::default_thread_count()). Does not change results.
  unsigned threads = 0;
};

struct Nsga2Result {
  std::size_t n_var = 0, n_obj = 0;
  std::vector<double> x;          ///< final population, row-major N x n_var
  std::vector<double> f;          ///< its objectives, N x n_obj
  std::vector<double> violation;  ///< its constraint violations
  std::vector<std::size_t> front; ///< indices of the feasible non-dominated members
  std::size_t generations = 0;    ///< generations after the initial population
  std::size_t evaluations = 0;    ///< objective evaluations in total
  /// Hypervolume of the feasible non-dominated set after generation k (k = 0: the initial
  /// population), and the evaluations done by then.
  std::vector<double> hv_history;
  std::vector<std::size_t> evaluations_history;
  bool converged = false;
  std::string stop_reason;
};

/// Called after each generation with (generation, hypervolume or 0); return false to stop.
using Nsga2Observer = std::function<bool(std::size_t, double)>;

/// Run NSGA-II on @p problem. Throws std::invalid_argument for bad options.
Nsga2Result run_nsga2(const MooProblem& problem, const Nsga2Options& options,
                      const Nsga2Observer& observer = {});

}  // namespace vca::design
