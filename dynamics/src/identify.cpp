#include <vca/dynamics/identify.hpp>

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>
#include <fmt/format.h>
#include <nlopt.hpp>
#include <unsupported/Eigen/MatrixFunctions>

#include <vca/common/csv.hpp>
#include <vca/common/error.hpp>

namespace vca::dynamics {

double IdentResult::omega_n() const { return std::sqrt(a0); }
double IdentResult::zeta() const { return a1 / (2 * std::sqrt(a0)); }

IdentData read_ident_data(const std::filesystem::path& file) {
  const common::CsvTable csv = common::read_csv(file);
  const std::string src = file.string();
  IdentData d{csv.values("t_s", src), csv.values("V_cmd_V", src), csv.values("x_mm", src)};
  if (d.t.size() < 20) throw common::InputError(src, "t_s", 0, fmt::format("need at least 20 samples, got {}", d.t.size()));
  const double Ts = (d.t.back() - d.t.front()) / static_cast<double>(d.t.size() - 1);
  if (!(Ts > 0)) throw common::InputError(src, "t_s", 0, "time must increase");
  for (std::size_t i = 1; i < d.t.size(); ++i)
    if (std::abs(d.t[i] - d.t[i - 1] - Ts) > 1e-6 * Ts + 1e-12)
      throw common::InputError(src, "t_s", 0,
                       fmt::format("samples must be uniformly spaced (step {} s at row {}, mean {} s)",
                                   d.t[i] - d.t[i - 1], i + 1, Ts));
  // Nothing to identify without an excitation or without a response: the fit would be any
  // plant at all (a constant x is matched exactly by x0 alone, "fit 100 %").
  if (std::all_of(d.V.begin(), d.V.end(), [](double v) { return v == 0; }))
    throw common::InputError(src, "V_cmd_V", 0, "the command is zero throughout: no excitation, nothing to identify");
  if (std::all_of(d.x.begin(), d.x.end(), [&](double v) { return v == d.x.front(); }))
    throw common::InputError(src, "x_mm", 0, "the position does not change: the data hold no response to identify");
  return d;
}

// Van Loan: exp([[A, B], [0, 0]] Ts) = [[Phi, Gamma], [0, 1]] for x' = A x + B u, u held.
std::vector<double> simulate_second_order(double K, double a1, double a0, double x0,
                                          const std::vector<double>& V, double Ts) {
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
  M(0, 1) = 1.0;
  M(1, 0) = -a0;
  M(1, 1) = -a1;
  M(1, 2) = K;
  const Eigen::Matrix3d E = (M * Ts).exp();
  const Eigen::Matrix2d Phi = E.topLeftCorner<2, 2>();
  const Eigen::Vector2d Gam = E.block<2, 1>(0, 2);
  // Deviation from the static equilibrium of the first command, so x0 is a plain offset.
  Eigen::Vector2d z(x0, 0.0);
  std::vector<double> y(V.size());
  for (std::size_t k = 0; k < V.size(); ++k) {
    y[k] = z[0];
    z = Phi * z + Gam * V[k];
  }
  return y;
}

namespace {

// Separable least squares (variable projection): for fixed (a1, a0) the output is linear in K
// and x0, y = K y_K + x0 y_0, so those two come from a 2 x 2 normal-equation solve and the
// optimiser only searches the two pole parameters.
struct Objective {
  const IdentData& d;
  double Ts;
  int evals = 0;
  double K = 0, x0 = 0;
  double sse_poles(double a1, double a0) {
    ++evals;
    const auto yK = simulate_second_order(1.0, a1, a0, 0.0, d.V, Ts);
    const auto y0 = simulate_second_order(0.0, a1, a0, 1.0, d.V, Ts);
    double A11 = 0, A12 = 0, A22 = 0, b1 = 0, b2 = 0;
    for (std::size_t k = 0; k < yK.size(); ++k) {
      A11 += yK[k] * yK[k], A12 += yK[k] * y0[k], A22 += y0[k] * y0[k];
      b1 += yK[k] * d.x[k], b2 += y0[k] * d.x[k];
    }
    const double det = A11 * A22 - A12 * A12;
    if (!(std::abs(det) > 0) || !std::isfinite(det)) return 1e300;
    K = (b1 * A22 - b2 * A12) / det;
    x0 = (A11 * b2 - A12 * b1) / det;
    double s = 0;
    for (std::size_t k = 0; k < yK.size(); ++k) {
      const double e = K * yK[k] + x0 * y0[k] - d.x[k];
      s += e * e;
    }
    return std::isfinite(s) ? s : 1e300;
  }
};

// p = (log omega_n, log zeta): a1 = 2 zeta omega_n, a0 = omega_n^2.
double nlopt_objective(const std::vector<double>& p, std::vector<double>&, void* data) {
  const double wn = std::exp(p[0]), z = std::exp(p[1]);
  return static_cast<Objective*>(data)->sse_poles(2 * z * wn, wn * wn);
}

}  // namespace

IdentResult identify_second_order(const IdentData& d) {
  const double Ts = (d.t.back() - d.t.front()) / static_cast<double>(d.t.size() - 1);
  Objective obj{d, Ts};
  // Start: the best of a coarse grid, omega_n in [0.5, 0.5/Ts] rad/s (40 log steps) x
  // zeta in [0.03, 3] (25 log steps); this brackets every resolvable second-order plant.
  const double lw0 = std::log(0.5), lw1 = std::log(0.5 / Ts), lz0 = std::log(0.03), lz1 = std::log(3.0);
  std::vector<double> p = {lw0, lz0};
  double best = 1e300;
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 25; ++j) {
      const std::vector<double> q = {lw0 + (lw1 - lw0) * i / 39.0, lz0 + (lz1 - lz0) * j / 24.0};
      std::vector<double> g;
      const double f = nlopt_objective(q, g, &obj);
      if (f < best) best = f, p = q;
    }
  nlopt::opt opt(nlopt::LN_BOBYQA, 2);
  opt.set_lower_bounds({lw0, lz0});
  opt.set_upper_bounds({lw1, lz1});
  opt.set_min_objective(nlopt_objective, &obj);
  opt.set_xtol_rel(1e-12);
  opt.set_ftol_rel(1e-15);
  opt.set_maxeval(5000);
  opt.set_initial_step({0.05, 0.05});
  double f = 0;
  try {
    opt.optimize(p, f);
  } catch (const std::exception& e) {
    throw common::SolverError(fmt::format("identification: NLopt BOBYQA failed: {}", e.what()));
  }
  IdentResult r;
  const double wn = std::exp(p[0]), zeta = std::exp(p[1]);
  r.a1 = 2 * zeta * wn, r.a0 = wn * wn;
  obj.sse_poles(r.a1, r.a0);
  r.K = obj.K, r.x0 = obj.x0;
  r.evaluations = obj.evals;
  r.x_fit = simulate_second_order(r.K, r.a1, r.a0, r.x0, d.V, Ts);
  const std::size_t n = d.x.size();
  double mean = 0;
  for (double v : d.x) mean += v / static_cast<double>(n);
  double se = 0, sv = 0;
  for (std::size_t k = 0; k < n; ++k) {
    se += (r.x_fit[k] - d.x[k]) * (r.x_fit[k] - d.x[k]);
    sv += (d.x[k] - mean) * (d.x[k] - mean);
  }
  r.rms_residual = std::sqrt(se / static_cast<double>(n));
  r.fit_percent = 100.0 * (1.0 - std::sqrt(se / std::max(sv, 1e-300)));
  // Gauss-Newton covariance in the natural parameters (K, a1, a0, x0), central differences.
  Eigen::MatrixXd J(static_cast<Eigen::Index>(n), 4);
  const double nat[4] = {r.K, r.a1, r.a0, r.x0};
  for (int j = 0; j < 4; ++j) {
    double hp[4] = {nat[0], nat[1], nat[2], nat[3]}, hm[4] = {nat[0], nat[1], nat[2], nat[3]};
    const double h = 1e-6 * std::max(std::abs(nat[j]), 1.0);
    hp[j] += h, hm[j] -= h;
    const auto yp = simulate_second_order(hp[0], hp[1], hp[2], hp[3], d.V, Ts);
    const auto ym = simulate_second_order(hm[0], hm[1], hm[2], hm[3], d.V, Ts);
    for (std::size_t k = 0; k < n; ++k) J(static_cast<Eigen::Index>(k), j) = (yp[k] - ym[k]) / (2 * h);
  }
  const double s2 = se / static_cast<double>(n - 4);
  const Eigen::Matrix4d cov = s2 * (J.transpose() * J).inverse();
  r.se_K = std::sqrt(cov(0, 0)), r.se_a1 = std::sqrt(cov(1, 1)), r.se_a0 = std::sqrt(cov(2, 2));
  return r;
}

}  // namespace vca::dynamics
