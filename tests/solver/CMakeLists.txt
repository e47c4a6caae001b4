# Solver tests (issue 3). One gtest executable; everything here is fast (label unit) unless
# registered with LABEL slow.
vca_add_gtest(test_solver
  SOURCES test_meshes.cpp test_quadrature.cpp test_bh_curve.cpp test_kernels.cpp test_sparse_cholesky.cpp
          test_convergence.cpp test_analytic.cpp test_nonlinear.cpp
  DEPS vca::solver vca::casefile vca::test_support)
