#pragma once
// Newton-Raphson with a line search for the minimisation of a convex energy Pi(x) whose gradient
// is the residual R(x) and whose Hessian (the Jacobian K) is SPD. docs/theory.md (T2.23)-(T2.25).
//
//   K(x_k) dx = -R(x_k);  x_{k+1} = x_k + alpha dx                                    (T2.23)
//   g(alpha) = dx . R(x_k + alpha dx) is increasing (Pi convex), g(0) < 0, its root the minimum
//   of Pi along dx (T2.24):
//     |R(x_k + dx)| >= |R(x_k)|: alpha = root of g in (0, 1) by Illinois regula falsi;
//     else if g(1) < -0.1 |g(0)| (step short of the minimum): alpha = g0 / (g0 - g1) <= 2 if that
//     lowers |R| further; else alpha = 1.
//   converged when |R(x_{k+1})| <= rtol_R |R_ref| and |alpha dx|_inf <= rtol_dx |x_{k+1}|_inf   (T2.25)
// A linear system (one Newton step is exact) stops after the first step if the residual is small.
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace vca::solver {

struct NewtonOptions {
  /// Defaults: near the solution |e_{k+1}| ~ C |e_k|^2 with |e_k| ~ |dx_k| and C ~ 20 measured on
  /// the paper case, so stopping after a step with |dx| <= 1e-6 |x| leaves an iteration error
  /// ~1e-11 relative, far below the discretisation error (1e-4..1e-3); rtol_residual = 1e-8 is
  /// well above the round-off floor of |R| (~3e-14 on the paper case).
  int max_iterations = 40;
  double rtol_residual = 1e-8;  ///< |R| / |R_ref|
  double rtol_update = 1e-6;    ///< |alpha dx|_inf / |x|_inf
  bool line_search = true;
  int max_line_search = 12;     ///< residual evaluations per line search
  /// As DOLFINx's NewtonSolver::error_on_nonconvergence: true = MagnetostaticSolver::solve throws
  /// ConvergenceError (or SolverError for a Jacobian that cannot be factorised); false = it
  /// returns the last iterate with Solution::converged = false and the reason, and the caller
  /// decides (a sweep marks the position and goes on).
  bool error_on_nonconvergence = true;
};

/// One Newton iteration, as reported to callers and logs.
struct NewtonStep {
  int iteration = 0;           ///< 1-based
  double residual = 0;         ///< |R(x_k)| / |R_ref| before the step
  double residual_after = 0;   ///< |R(x_{k+1})| / |R_ref|
  double update = 0;           ///< |alpha dx|_inf / |x_{k+1}|_inf
  double step_length = 1;      ///< alpha
  int line_search_evals = 0;   ///< extra residual evaluations of the line search
};

/// The nonlinear system as seen by Newton (free unknowns only).
struct NewtonSystem {
  /// r = R(x).
  std::function<void(const Eigen::VectorXd& x, Eigen::VectorXd& r)> residual;
  /// Assemble and factorise K(x); throws vca::SolverError on failure (not positive definite).
  std::function<void(const Eigen::VectorXd& x, int iteration)> factorize;
  /// dx = K^{-1} b with the current factor.
  std::function<void(const Eigen::VectorXd& b, Eigen::VectorXd& dx)> solve;
  bool linear = false;
};

struct NewtonResult {
  bool converged = false;
  std::vector<NewtonStep> history;
  double final_residual = 0;  ///< |R| / |R_ref| at the returned x
  std::string reason;         ///< why it stopped when not converged
};

/// Iterate from @p x (in/out). @p residual_scale is |R_ref| (> 0). Does not throw on
/// non-convergence (the caller words the error with its diagnostics); exceptions from the
/// callbacks propagate.
NewtonResult newton_solve(const NewtonSystem& sys, Eigen::VectorXd& x, double residual_scale,
                          const NewtonOptions& options);

/// The history as a small table for logs and error messages.
std::string format_history(const std::vector<NewtonStep>& history);

}  // namespace vca::solver
