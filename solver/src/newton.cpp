#include <vca/solver/newton.hpp>

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace vca::solver {

namespace {
double inf_norm(const Eigen::VectorXd& v) { return v.size() ? v.cwiseAbs().maxCoeff() : 0.0; }
}  // namespace

NewtonResult newton_solve(const NewtonSystem& sys, Eigen::VectorXd& x, double residual_scale,
                          const NewtonOptions& opt) {
  NewtonResult res;
  const Eigen::Index n = x.size();
  Eigen::VectorXd r(n), dx(n), xt(n), rt(n), x2(n), r2(n);
  sys.residual(x, r);
  double rnorm = r.norm() / residual_scale;
  res.final_residual = rnorm;
  if (!std::isfinite(rnorm)) {
    res.reason = "residual is not finite at the initial guess";
    return res;
  }
  for (int k = 1; k <= opt.max_iterations; ++k) {
    NewtonStep step;
    step.iteration = k;
    step.residual = rnorm;
    sys.factorize(x, k);
    sys.solve(-r, dx);
    // (T2.24) line search on g(alpha) = dx . R(x + alpha dx); g(0) = -R.K^{-1}R < 0.
    double alpha = 1;
    xt = x + dx;
    sys.residual(xt, rt);
    double rt_norm = rt.norm() / residual_scale;
    if (opt.line_search && !sys.linear && !(rt_norm < rnorm)) {
      const double g0 = dx.dot(r);
      double g1 = dx.dot(rt);
      if (!std::isfinite(g1) || g1 > 0) {
        // Bracket [a, b] with g(a) < 0 < g(b); Illinois regula falsi (non-finite g -> bisection).
        double a = 0, ga = g0, b = 1, gb = std::isfinite(g1) ? g1 : INFINITY;
        int side = 0;
        for (int it = 0; it < opt.max_line_search; ++it) {
          alpha = std::isfinite(gb) ? (a * gb - b * ga) / (gb - ga) : 0.5 * (a + b);
          if (!(alpha > a && alpha < b)) alpha = 0.5 * (a + b);
          xt = x + alpha * dx;
          sys.residual(xt, rt);
          ++step.line_search_evals;
          const double g = dx.dot(rt);
          if (!std::isfinite(g)) {
            b = alpha;
            gb = INFINITY;
            continue;
          }
          if (std::abs(g) <= 0.1 * std::abs(g0)) break;  // close enough to the minimum along dx
          if (g < 0) {
            a = alpha;
            ga = g;
            if (side == -1) gb *= 0.5;
            side = -1;
          } else {
            b = alpha;
            gb = g;
            if (side == +1) ga *= 0.5;
            side = +1;
          }
        }
        rt_norm = rt.norm() / residual_scale;
      }
      // g1 <= 0: Pi still decreases at alpha = 1 although |R| grew; the full step is kept.
    }
    if (opt.line_search && !sys.linear && alpha == 1 && rt_norm < rnorm) {
      // (T2.24) The full step fell short of the minimum along dx (g(1) < 0, typical while iron
      // saturates: the tangent from below under-predicts H): try the secant root of g,
      // alpha = g0 / (g0 - g1) (capped at 2), and keep it if it lowers |R|.
      const double g0 = dx.dot(r), g1 = dx.dot(rt);
      if (g1 < 0 && std::abs(g1) > 0.1 * std::abs(g0)) {
        const double a2 = std::min(2.0, g0 / (g0 - g1));
        x2 = x + a2 * dx;
        sys.residual(x2, r2);
        ++step.line_search_evals;
        const double r2n = r2.norm() / residual_scale;
        if (r2n < rt_norm) {
          alpha = a2;
          xt = x2;
          rt = r2;
          rt_norm = r2n;
        }
      }
    }
    x = xt;
    r = rt;
    rnorm = rt_norm;
    step.step_length = alpha;
    step.update = (alpha * dx).lpNorm<Eigen::Infinity>() / std::max(inf_norm(x), 1e-300);
    step.residual_after = rnorm;
    res.history.push_back(step);
    res.final_residual = rnorm;
    if (!std::isfinite(rnorm)) {
      res.reason = fmt::format("residual became non-finite at iteration {}", k);
      return res;
    }
    // (T2.25)
    if (rnorm <= opt.rtol_residual && (sys.linear || step.update <= opt.rtol_update)) {
      res.converged = true;
      return res;
    }
  }
  res.reason = fmt::format("no convergence in {} Newton iterations (residual {:.3e} vs tolerance {:.1e}, last "
                           "update {:.3e} vs {:.1e})",
                           opt.max_iterations, rnorm, opt.rtol_residual,
                           res.history.empty() ? 0.0 : res.history.back().update, opt.rtol_update);
  return res;
}

std::string format_history(const std::vector<NewtonStep>& history) {
  std::string s = "  iter  residual     update       alpha   ls\n";
  for (const auto& h : history)
    s += fmt::format("  {:4d}  {:.3e}  {:.3e}  {:.4f}  {:2d}\n", h.iteration, h.residual, h.update, h.step_length,
                     h.line_search_evals);
  return s;
}

}  // namespace vca::solver
