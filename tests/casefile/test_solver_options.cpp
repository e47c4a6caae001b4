// The [solver] section of a case file (docs/case-format.md): values, defaults, strictness.
#include <gtest/gtest.h>

#include <vca/common/error.hpp>
#include <vca/solver/solver_options.hpp>

#include "readers.hpp"

using namespace vca;

namespace {
solver::SolverOptions read(const std::string& text) {
  return casefile::detail::read_solver(toml::parse(text), "inline.toml");
}
}  // namespace

TEST(SolverOptions, DefaultsWithoutSection) {
  const auto o = read(("name = 'x'\n"));
  EXPECT_EQ(o.order, 0);  // the [mesh] order applies
  mesh::Problem pb;
  pb.mesh.order = 1;
  solver::apply_order(o, pb);
  EXPECT_EQ(pb.mesh.order, 1);
  EXPECT_EQ(solver::effective_quadrature_degree(o, 2), 4);
  EXPECT_EQ(solver::effective_quadrature_degree(o, 1), 2);
  EXPECT_DOUBLE_EQ(o.newton.rtol_residual, 1e-8);
}

TEST(SolverOptions, ReadsEveryKey) {
  const auto o = read((
      "[solver]\norder = 1\nquadrature_degree = 5\nmax_newton_iterations = 12\nresidual_tol = 1e-9\n"
      "update_tol = 1e-7\nline_search = false\nfactorization = 'simplicial'\n"));
  EXPECT_EQ(o.order, 1);
  mesh::Problem pb;
  solver::apply_order(o, pb);
  EXPECT_EQ(pb.mesh.order, 1);
  EXPECT_EQ(o.quadrature_degree, 5);
  EXPECT_EQ(o.newton.max_iterations, 12);
  EXPECT_DOUBLE_EQ(o.newton.rtol_residual, 1e-9);
  EXPECT_DOUBLE_EQ(o.newton.rtol_update, 1e-7);
  EXPECT_FALSE(o.newton.line_search);
  EXPECT_EQ(o.factorization, solver::FactorMethod::Simplicial);
}

TEST(SolverOptions, RejectsUnknownKeysAndBadValues) {
  EXPECT_THROW(read(("[solver]\nordr = 2\n")), common::InputError);
  EXPECT_THROW(read(("[solver]\norder = 3\n")), common::InputError);
  EXPECT_THROW(read(("[solver]\nresidual_tol = -1\n")), common::InputError);
  EXPECT_THROW(read(("[solver]\nfactorization = 'lu'\n")), common::InputError);
  EXPECT_THROW(read(("solver = 3\n")), common::InputError);
  try {
    read(("[solver]\n\nmax_newton_iterations = 0\n"));
    FAIL();
  } catch (const common::InputError& e) {
    EXPECT_EQ(e.key(), "solver.max_newton_iterations");
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.file(), "inline.toml");
  }
}
