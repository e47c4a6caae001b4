// CHOLMOD wrapper: solves an SPD system to round-off, reuses the symbolic analysis across
// numeric factorisations, reports (does not crash on) a matrix that is not positive definite,
// and runs on OpenBLAS.
#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include <Eigen/Dense>

#include <vca/common/error.hpp>

#include <vca/solver/blas_info.hpp>
#include <vca/solver/sparse_cholesky.hpp>

using namespace vca::solver;

namespace {
// 1-D Laplacian + shift, upper triangle in CSC: column j holds (j-1, j) and (j, j).
struct Tridiag {
  int n;
  std::vector<int> colptr, rowind;
  std::vector<double> values(double diag, double off) const {
    std::vector<double> v;
    for (int j = 0; j < n; ++j) {
      if (j > 0) v.push_back(off);
      v.push_back(diag);
    }
    return v;
  }
  explicit Tridiag(int n_) : n(n_) {
    colptr.push_back(0);
    for (int j = 0; j < n; ++j) {
      if (j > 0) rowind.push_back(j - 1);
      rowind.push_back(j);
      colptr.push_back(static_cast<int>(rowind.size()));
    }
  }
};
}  // namespace

class Cholesky : public ::testing::TestWithParam<FactorMethod> {};

TEST_P(Cholesky, SolvesAndReusesAnalysis) {
  const int n = 200;
  const Tridiag T(n);
  SparseCholesky chol(GetParam());
  chol.analyze(n, T.colptr, T.rowind);
  for (double shift : {0.01, 1.0}) {
    const auto v = T.values(2 + shift, -1);
    ASSERT_TRUE(chol.factorize(v.data()).ok);
    Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, 1, 2), x(n);
    chol.solve(b.data(), x.data());
    // Residual of the tridiagonal system.
    double worst = 0;
    for (int i = 0; i < n; ++i) {
      double Ax = (2 + shift) * x[i];
      if (i > 0) Ax -= x[i - 1];
      if (i + 1 < n) Ax -= x[i + 1];
      worst = std::max(worst, std::abs(Ax - b[i]));
    }
    EXPECT_LT(worst, 1e-12 * b.norm());
  }
  EXPECT_EQ(chol.factorizations(), 2);
}

TEST_P(Cholesky, ReportsIndefiniteMatrix) {
  const int n = 50;
  const Tridiag T(n);
  SparseCholesky chol(GetParam());
  chol.analyze(n, T.colptr, T.rowind);
  auto v = T.values(2.5, -1);
  v[static_cast<std::size_t>(T.colptr[31] - 1)] = -3;  // a negative diagonal at column 30
  const FactorStatus st = chol.factorize(v.data());
  EXPECT_FALSE(st.ok);
  EXPECT_TRUE(st.not_positive_definite);
  EXPECT_GE(st.column, 0);
  EXPECT_FALSE(chol.factorized());
  Eigen::VectorXd b = Eigen::VectorXd::Ones(n), x(n);
  EXPECT_THROW(chol.solve(b.data(), x.data()), vca::common::SolverError);
}

INSTANTIATE_TEST_SUITE_P(Methods, Cholesky,
                         ::testing::Values(FactorMethod::Simplicial, FactorMethod::Supernodal, FactorMethod::Auto));

TEST(Cholesky, TwoObjectsOnTwoThreads) {
  const int n = 3000;
  const Tridiag T(n);
  double res[2] = {1, 1};
  auto work = [&](int k) {
    SparseCholesky chol(FactorMethod::Supernodal);
    chol.analyze(n, T.colptr, T.rowind);
    const auto v = T.values(2.0 + 0.1 * (k + 1), -1);
    for (int rep = 0; rep < 20; ++rep) chol.factorize(v.data());
    Eigen::VectorXd b = Eigen::VectorXd::Ones(n), x(n);
    chol.solve(b.data(), x.data());
    double worst = 0;
    for (int i = 0; i < n; ++i) {
      double Ax = (2.0 + 0.1 * (k + 1)) * x[i];
      if (i > 0) Ax -= x[i - 1];
      if (i + 1 < n) Ax -= x[i + 1];
      worst = std::max(worst, std::abs(Ax - 1));
    }
    res[k] = worst;
  };
  std::thread t0(work, 0), t1(work, 1);
  t0.join();
  t1.join();
  EXPECT_LT(res[0], 1e-12);
  EXPECT_LT(res[1], 1e-12);
}

TEST(Blas, OpenBlasIsTheBlasInUse) {
  // scripts/install-deps installs libopenblas-dev, which Debian's alternatives make libblas.so.3.
  EXPECT_TRUE(blas_is_openblas()) << blas_description();
}
