// RODAS integrator: convergence order on problems with exact solutions, embedded estimate order,
// dense output order, stiff stability (Prothero-Robinson), and the small LU.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include <vca/dynamics/rodas.hpp>

using namespace vca::dynamics;

namespace {

// y' = -2 t y^2, y(0) = 1  ->  y = 1/(1 + t^2)  (nonlinear, non-autonomous: exercises f_t).
struct Riccati {
  using Vec = Eigen::Matrix<double, 1, 1>;
  using Mat = Eigen::Matrix<double, 1, 1>;
  void rhs(double t, const Vec& y, Vec& f) { f[0] = -2 * t * y[0] * y[0]; }
  void jacobian(double t, const Vec& y, const Vec&, Mat& J, Vec& ft) {
    J(0, 0) = -4 * t * y[0];
    ft[0] = -2 * y[0] * y[0];
  }
  static double exact(double t) { return 1.0 / (1.0 + t * t); }
};

// Two coupled nonlinear states with exact solution u = e^-t, v = e^-2t... written as
// u' = -u, v' = -2 u^2 (since (e^-2t)' = -2 e^-2t = -2 u^2). A quadrature-like second row.
struct Coupled {
  using Vec = Eigen::Matrix<double, 2, 1>;
  using Mat = Eigen::Matrix<double, 2, 2>;
  void rhs(double, const Vec& y, Vec& f) { f << -y[0], -2 * y[0] * y[0]; }
  void jacobian(double, const Vec& y, const Vec&, Mat& J, Vec& ft) {
    J << -1, 0, -4 * y[0], 0;
    ft.setZero();
  }
};

// Prothero-Robinson: y' = lambda (y - sin t) + cos t, exact y = sin t, lambda = -1e6.
struct ProtheroRobinson {
  using Vec = Eigen::Matrix<double, 1, 1>;
  using Mat = Eigen::Matrix<double, 1, 1>;
  double lambda = -1e6;
  void rhs(double t, const Vec& y, Vec& f) { f[0] = lambda * (y[0] - std::sin(t)) + std::cos(t); }
  void jacobian(double t, const Vec&, const Vec&, Mat& J, Vec& ft) {
    J(0, 0) = lambda;
    ft[0] = -lambda * std::cos(t) - std::sin(t);
  }
};

template <class Sys, int N, int ND = N>
double integrate_fixed(Sys& sys, Eigen::Matrix<double, N, 1> y, double T, int n,
                       double* dense_err = nullptr, double (*exact)(double) = nullptr) {
  Rodas<N, ND> st;
  const double h = T / n;
  double worst = 0;
  for (int i = 0; i < n; ++i) {
    Eigen::Matrix<double, N, 1> f0;
    sys.rhs(i * h, y, f0);
    st.step(sys, i * h, y, f0, h);
    if (dense_err && exact) worst = std::max(worst, std::abs(st.dense(0.5)[0] - exact((i + 0.5) * h)));
    y = st.result();
  }
  if (dense_err) *dense_err = worst;
  return y[0];
}

double slope(double e_coarse, double e_fine) { return std::log2(e_coarse / e_fine); }

}  // namespace

// Global error at T = 2 with n = 20 ... 320 steps: the observed order approaches 4 from above
// (4.5, 4.3, 4.2, ...: the h^5 term still shows at the coarse end). Asserted: every observed
// order >= 3.8, and the finest within 4 +- 0.25; round-off (1e-16) stays far below the errors.
TEST(Rodas, FourthOrderOnNonlinearNonautonomousProblem) {
  Riccati sys;
  std::vector<double> err;
  for (int n : {20, 40, 80, 160, 320}) {
    Eigen::Matrix<double, 1, 1> y0;
    y0 << 1.0;
    err.push_back(std::abs(integrate_fixed<Riccati, 1>(sys, y0, 2.0, n) - Riccati::exact(2.0)));
  }
  for (std::size_t i = 1; i < err.size(); ++i) {
    EXPECT_GT(slope(err[i - 1], err[i]), 3.8) << "n = " << (20 << i);
    std::printf("  n = %4d  error %.3e  observed order %.3f\n", 20 << i, err[i], slope(err[i - 1], err[i]));
  }
  EXPECT_NEAR(slope(err[err.size() - 2], err.back()), 4.0, 0.25);
  EXPECT_LT(err.back(), 1e-9);
}

// Quadrature block (ND = 1 < N = 2): the second component, whose Jacobian column is zero, is
// solved by forward substitution; the result must be 4th order as well.
TEST(Rodas, BlockQuadratureSolveKeepsOrder) {
  Coupled sys;
  std::vector<double> err_full, err_block;
  for (int n : {16, 32, 64, 128, 256}) {
    Eigen::Vector2d y0(1.0, 1.0);
    Rodas<2, 2> a;
    Rodas<2, 1> b;
    Eigen::Vector2d ya = y0, yb = y0;
    const double h = 3.0 / n;
    for (int i = 0; i < n; ++i) {
      Eigen::Vector2d f;
      sys.rhs(0, ya, f);
      a.step(sys, i * h, ya, f, h);
      ya = a.result();
      sys.rhs(0, yb, f);
      b.step(sys, i * h, yb, f, h);
      yb = b.result();
    }
    err_full.push_back(std::abs(ya[1] - std::exp(-6.0)));
    err_block.push_back(std::abs(yb[1] - std::exp(-6.0)));
    EXPECT_NEAR(ya[1], yb[1], 1e-14);  // same arithmetic up to round-off
  }
  for (std::size_t i = 1; i < err_block.size(); ++i) EXPECT_GT(slope(err_block[i - 1], err_block[i]), 3.8);
  EXPECT_NEAR(slope(err_block[err_block.size() - 2], err_block.back()), 4.0, 0.25);
}

// The embedded estimate err = k6 is y1 minus an order-3 solution: its size after one step from
// the same point scales like h^4 (local error of order 3).
TEST(Rodas, EmbeddedErrorEstimateIsThirdOrder) {
  Riccati sys;
  std::vector<double> est;
  for (double h : {0.2, 0.1, 0.05, 0.025}) {
    Rodas<1> st;
    Eigen::Matrix<double, 1, 1> y, f;
    y << Riccati::exact(0.5);
    sys.rhs(0.5, y, f);
    st.step(sys, 0.5, y, f, h);
    est.push_back(std::abs(st.error()[0]));
  }
  for (std::size_t i = 1; i < est.size(); ++i) EXPECT_NEAR(slope(est[i - 1], est[i]), 4.0, 0.35);
}

// Dense output (order 3): its error at mid-step converges at least like h^3 globally; with the
// local h^4 contribution dominating here we see ~4 (assert >= 3 - 0.2).
TEST(Rodas, DenseOutputConverges) {
  Riccati sys;
  std::vector<double> err;
  for (int n : {10, 20, 40, 80}) {
    Eigen::Matrix<double, 1, 1> y0;
    y0 << 1.0;
    double de = 0;
    integrate_fixed<Riccati, 1>(sys, y0, 2.0, n, &de, &Riccati::exact);
    err.push_back(de);
  }
  for (std::size_t i = 1; i < err.size(); ++i) EXPECT_GT(slope(err[i - 1], err[i]), 2.8);
  EXPECT_LT(err.back(), 1e-6);
}

// Stiff stability and accuracy: with h |lambda| = 1e5 (far outside any explicit method's
// stability region) the stiffly accurate L-stable scheme follows y = sin t; the error is
// O(h^2/|lambda|)-small for this problem (Hairer & Wanner IV.15), below 1e-6 here.
TEST(Rodas, StiffProtheroRobinsonIsStableAndAccurate) {
  ProtheroRobinson sys;
  for (int n : {10, 20, 50}) {
    Eigen::Matrix<double, 1, 1> y0;
    y0 << 0.0;
    const double yT = integrate_fixed<ProtheroRobinson, 1>(sys, y0, 1.0, n);
    EXPECT_NEAR(yT, std::sin(1.0), 1e-6) << "n = " << n;
  }
}

TEST(Rodas, SmallLuSolvesLikeEigen) {
  std::mt19937_64 gen(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::Matrix<double, 6, 6> A;
    Eigen::Matrix<double, 6, 1> b;
    for (int i = 0; i < 6; ++i) {
      b[i] = u(gen);
      for (int j = 0; j < 6; ++j) A(i, j) = u(gen);
    }
    A(0, 0) = 1e-14;  // forces pivoting
    SmallLU<6> lu;
    lu.factor(A);
    const Eigen::Matrix<double, 6, 1> x = lu.solve(b), xe = A.partialPivLu().solve(b);
    EXPECT_LT((x - xe).norm(), 1e-10 * xe.norm());
  }
}

TEST(Rodas, StepSizeUpdateIsBounded) {
  EXPECT_DOUBLE_EQ(next_step(1.0, 0.0, false), 6.0);
  EXPECT_DOUBLE_EQ(next_step(1.0, 1e6, false), 0.2);
  EXPECT_DOUBLE_EQ(next_step(1.0, 1e-6, true), 1.0);
  EXPECT_NEAR(next_step(1.0, 1.0, false), 0.9, 1e-15);
}
