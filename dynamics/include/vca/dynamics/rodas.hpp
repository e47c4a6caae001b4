#pragma once
// RODAS: a stiffly accurate, L-stable Rosenbrock method of order 4 with an embedded order-3
// error estimate and an order-3 dense output (Hairer & Wanner, "Solving Ordinary Differential
// Equations II", 2nd ed., Springer 1996, section VI.4, code RODAS; coefficients as in
// Hairer's rodas.f, METH = 1, which is also the scheme of Boost.Odeint's rosenbrock4).
//                                                                     docs/theory.md (T6.20)
// One step from (t, y) with step h, J = df/dy(t, y), f_t = df/dt(t, y), gamma = 1/4:
//   (I/(gamma h) - J) k_i = f(t + c_i h, y + sum_{j<i} a_ij k_j) + sum_{j<i} (c_ij / h) k_j
//                           + d_i h f_t,              i = 1..6  (c_1 = 0, no f-sum for i = 1)
//   y_1 = y + a51 k1 + a52 k2 + a53 k3 + a54 k4 + k5 + k6   (stiffly accurate)
//   err = k6                                               (y_1 minus the order-3 solution)
//   dense: y(t + s h) = (1-s) y + s (y_1 + (1-s)(q1 + s q2)),  q1 = sum d2j k_j, q2 = sum d3j k_j
// The order is 4 only with the exact Jacobian; a finite-difference one (fd_jacobian) is exact
// to ~1e-8 relative, which shows only far below the tolerances used here.
#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

namespace vca::dynamics {

// Block structure: the last N - ND components are quadratures (their Jacobian columns are zero),
// so I/(gamma h) - J = [A 0; C I/(gamma h)] and only the ND x ND block A is factorised; the
// quadrature increments follow by forward substitution. ND = N: the plain method.
/// Gaussian elimination with partial pivoting for a small fixed-size matrix (loops with
/// compile-time bounds; Eigen's blocked LU is built for large matrices and costs more here).
template <int n>
class SmallLU {
 public:
  using M = Eigen::Matrix<double, n, n>;
  using V = Eigen::Matrix<double, n, 1>;
  void factor(const M& A) {
    lu_ = A;
    for (int k = 0; k < n; ++k) {
      int p = k;
      for (int i = k + 1; i < n; ++i)
        if (std::abs(lu_(i, k)) > std::abs(lu_(p, k))) p = i;
      perm_[k] = p;
      if (p != k) lu_.row(k).swap(lu_.row(p));
      const double inv = 1.0 / lu_(k, k);
      inv_diag_[k] = inv;
      for (int i = k + 1; i < n; ++i) {
        const double l = lu_(i, k) * inv;
        lu_(i, k) = l;
        for (int j = k + 1; j < n; ++j) lu_(i, j) -= l * lu_(k, j);
      }
    }
  }
  V solve(V b) const {
    for (int k = 0; k < n; ++k)
      if (perm_[k] != k) std::swap(b[k], b[perm_[k]]);
    for (int i = 1; i < n; ++i)
      for (int j = 0; j < i; ++j) b[i] -= lu_(i, j) * b[j];
    for (int i = n - 1; i >= 0; --i) {
      for (int j = i + 1; j < n; ++j) b[i] -= lu_(i, j) * b[j];
      b[i] *= inv_diag_[i];  // a multiplication: a chain of n divisions is the solve's bottleneck
    }
    return b;
  }

 private:
  M lu_;
  double inv_diag_[n] = {};  // 1 / U(k, k)
  int perm_[n] = {};
};

template <int N, int ND = N>
class Rodas {
 public:
  using Vec = Eigen::Matrix<double, N, 1>;
  using Mat = Eigen::Matrix<double, N, N>;
  static constexpr int NQ = N - ND;

  /// One step. @p sys has rhs(t, y, f) and jacobian(t, y, f0, J, f_t).
  /// After the call, result() is y(t+h), error() the local error estimate, dense(s) the
  /// interpolant on [t, t+h]. No state is changed if the caller rejects the step.
  /// @p same_point: (t, y) are those of the previous call (a rejected or shortened step): the
  /// Jacobian is reused as it is the same matrix; only the factorisation changes with h.
  template <class System>
  void step(System& sys, double t, const Vec& y, const Vec& f0, double h, bool same_point = false) {
    t_ = t;
    h_ = h;
    y0_ = y;
    if (!same_point) sys.jacobian(t, y, f0, J_, ft_);
    ighm_ = 1.0 / (gamma * h);
    gh_ = gamma * h;
    Eigen::Matrix<double, ND, ND> A = -J_.template topLeftCorner<ND, ND>();
    A.diagonal().array() += ighm_;
    lu_.factor(A);
    const double ih = 1.0 / h;
    Vec rhs = f0 + (h * d1) * ft_;
    k1_ = solve(rhs);
    tmp_ = y + a21 * k1_;
    sys.rhs(t + c2 * h, tmp_, f_);
    rhs = f_ + (h * d2) * ft_ + (c21 * ih) * k1_;
    k2_ = solve(rhs);
    tmp_ = y + a31 * k1_ + a32 * k2_;
    sys.rhs(t + c3 * h, tmp_, f_);
    rhs = f_ + (h * d3) * ft_ + ih * (c31 * k1_ + c32 * k2_);
    k3_ = solve(rhs);
    tmp_ = y + a41 * k1_ + a42 * k2_ + a43 * k3_;
    sys.rhs(t + c4 * h, tmp_, f_);
    rhs = f_ + (h * d4) * ft_ + ih * (c41 * k1_ + c42 * k2_ + c43 * k3_);
    k4_ = solve(rhs);
    tmp_ = y + a51 * k1_ + a52 * k2_ + a53 * k3_ + a54 * k4_;
    sys.rhs(t + h, tmp_, f_);
    rhs = f_ + ih * (c51 * k1_ + c52 * k2_ + c53 * k3_ + c54 * k4_);
    k5_ = solve(rhs);
    tmp_ += k5_;
    sys.rhs(t + h, tmp_, f_);
    rhs = f_ + ih * (c61 * k1_ + c62 * k2_ + c63 * k3_ + c64 * k4_ + c65 * k5_);
    err_ = solve(rhs);
    y1_ = tmp_ + err_;
    q1_ = d21 * k1_ + d22 * k2_ + d23 * k3_ + d24 * k4_ + d25 * k5_;
    q2_ = d31 * k1_ + d32 * k2_ + d33 * k3_ + d34 * k4_ + d35 * k5_;
  }

  // Solve (I/(gamma h) - J) k = r using the block structure.
  Vec solve(const Vec& r) const {
    Vec k;
    k.template head<ND>() = lu_.solve(r.template head<ND>());
    if constexpr (NQ > 0)
      k.template tail<NQ>() = (r.template tail<NQ>() +
                               J_.template bottomLeftCorner<NQ, ND>() * k.template head<ND>()) *
                              gh_;
    return k;
  }

  const Vec& result() const { return y1_; }
  const Vec& error() const { return err_; }
  double t0() const { return t_; }
  double h() const { return h_; }
  /// Interpolant at t0 + s h, 0 <= s <= 1 (order 3).
  Vec dense(double s) const {
    const double s1 = 1.0 - s;
    return s1 * y0_ + s * (y1_ + s1 * (q1_ + s * q2_));
  }

  /// Weighted RMS norm of the error: sqrt(mean((err_i / (atol_i + rtol max|y_i|))^2)).
  double error_norm(const Vec& atol, double rtol) const {
    const Vec sc = atol.array() + rtol * y0_.array().abs().max(y1_.array().abs());
    return std::sqrt((err_.array() / sc.array()).square().mean());
  }
  /// The same with rtol times a factor per component (@p rtol_w; all ones: the norm above, bit for bit).
  double error_norm(const Vec& atol, double rtol, const Vec& rtol_w) const {
    const Vec sc = atol.array() + (rtol * rtol_w.array()) * y0_.array().abs().max(y1_.array().abs());
    return std::sqrt((err_.array() / sc.array()).square().mean());
  }

  // Coefficients (Hairer & Wanner, RODAS, METH = 1).
  static constexpr double gamma = 0.25;
  static constexpr double c2 = 0.386, c3 = 0.21, c4 = 0.63;
  // d4 < 0 as in Hairer's rodas.f: it is what makes the step exact for y' = t (the f_t order
  // condition, checked by test_rodas); Boost 1.74's rosenbrock4 has +0.0362.
  static constexpr double d1 = 0.25, d2 = -0.1043, d3 = 0.1035, d4 = -0.3620000000000023e-01;
  static constexpr double a21 = 0.1544000000000000e+01;
  static constexpr double a31 = 0.9466785280815826e+00, a32 = 0.2557011698983284e+00;
  static constexpr double a41 = 0.3314825187068521e+01, a42 = 0.2896124015972201e+01,
                          a43 = 0.9986419139977817e+00;
  static constexpr double a51 = 0.1221224509226641e+01, a52 = 0.6019134481288629e+01,
                          a53 = 0.1253708332932087e+02, a54 = -0.6878860361058950e+00;
  static constexpr double c21 = -0.5668800000000000e+01;
  static constexpr double c31 = -0.2430093356833875e+01, c32 = -0.2063599157091915e+00;
  static constexpr double c41 = -0.1073529058151375e+00, c42 = -0.9594562251023355e+01,
                          c43 = -0.2047028614809616e+02;
  static constexpr double c51 = 0.7496443313967647e+01, c52 = -0.1024680431464352e+02,
                          c53 = -0.3399990352819905e+02, c54 = 0.1170890893206160e+02;
  static constexpr double c61 = 0.8083246795921522e+01, c62 = -0.7981132988064893e+01,
                          c63 = -0.3152159432874371e+02, c64 = 0.1631930543123136e+02,
                          c65 = -0.6058818238834054e+01;
  static constexpr double d21 = 0.1012623508344586e+02, d22 = -0.7487995877610167e+01,
                          d23 = -0.3480091861555747e+02, d24 = -0.7992771707568823e+01,
                          d25 = 0.1025137723295662e+01;
  static constexpr double d31 = -0.6762803392801253e+00, d32 = 0.6087714651680015e+01,
                          d33 = 0.1643084320892478e+02, d34 = 0.2476722511418386e+02,
                          d35 = -0.6594389125716872e+01;

 private:
  double t_ = 0, h_ = 0;
  Vec y0_, y1_, err_, k1_, k2_, k3_, k4_, k5_, q1_, q2_, tmp_, f_, ft_;
  Mat J_;
  double ighm_ = 0, gh_ = 0;  // 1/(gamma h), gamma h
  SmallLU<ND> lu_;
};

/// Step-size update after a step with weighted error norm @p err (order-3 estimate):
/// h_new = h * clamp(0.9 err^(-1/4), 0.2, 6); after a rejection at most h * 1.
inline double next_step(double h, double err, bool rejected_before) {
  double fac = err > 0 ? 0.9 * std::pow(err, -0.25) : 6.0;
  fac = std::clamp(fac, 0.2, rejected_before ? 1.0 : 6.0);
  return h * fac;
}

/// Forward-difference Jacobian and time derivative of sys.rhs for the columns [0, n_cols)
/// (later columns are assumed to be zero: quadrature states that feed nothing back).
/// Increment per column: sqrt(eps) * max(|y_j|, scale_j).
template <int N, class System>
void fd_jacobian(System& sys, double t, const Eigen::Matrix<double, N, 1>& y,
                 const Eigen::Matrix<double, N, 1>& f0, Eigen::Matrix<double, N, N>& J,
                 Eigen::Matrix<double, N, 1>& ft, const Eigen::Matrix<double, N, 1>& scale,
                 int n_cols, bool autonomous) {
  const double sq = 1.4901161193847656e-08;  // sqrt(2^-52)
  Eigen::Matrix<double, N, 1> yp = y, fp;
  J.setZero();
  for (int j = 0; j < n_cols; ++j) {
    const double dy = sq * std::max(std::abs(y[j]), scale[j]);
    yp[j] = y[j] + dy;
    sys.rhs(t, yp, fp);
    J.col(j) = (fp - f0) / (yp[j] - y[j]);
    yp[j] = y[j];
  }
  if (autonomous) {
    ft.setZero();
  } else {
    const double dt = sq * std::max(std::abs(t), 1e-3);
    sys.rhs(t + dt, y, fp);
    ft = (fp - f0) / dt;
  }
}

}  // namespace vca::dynamics
