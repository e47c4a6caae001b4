// Nonlinear solution on the paper case (cases/paper_cvca.toml, steel 1010, NdFeB N42):
// quadratic convergence of Newton at the end, independence of the initial guess, a linear B-H
// table reproducing the linear solver to round-off, the incremental response against finite
// differences of two nonlinear solves, the frozen-permeability response against an independent
// linear solve, two solves on two threads, and the diagnostics on failure.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <thread>

#include <vca/common/constants.hpp>
#include <vca/casefile/case.hpp>
#include <vca/mesh/mesher.hpp>
#include <vca/solver/magnetostatic_solver.hpp>

#include "test_meshes.hpp"

using namespace vca;
using namespace vca::solver;

namespace {

const casefile::Case& paper_case() {
  static const casefile::Case c = casefile::load_case(std::string(VCA_SOURCE_DIR) + "/cases/paper_cvca.toml");
  return c;
}

struct Paper {
  mesh::Problem pb;
  mesh::TriMesh m;
};

const Paper& paper(double x_mm = 0) {
  static std::map<double, Paper> cache;
  auto it = cache.find(x_mm);
  if (it == cache.end()) {
    Paper p;
    p.pb = paper_case().model.problem_at(x_mm * 1e-3);
    p.m = mesh::generate_mesh(p.pb);
    it = cache.emplace(x_mm, std::move(p)).first;
  }
  return it->second;
}

double max_rel_diff(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

}  // namespace

TEST(Nonlinear, PaperCaseNewtonConvergesQuadratically) {
  const Paper& p = paper();
  const Solution s = solve(p.pb, p.m);
  std::printf("%s", format_history(s.history).c_str());
  ASSERT_GE(s.history.size(), 3u);
  EXPECT_GT(s.B_max_iron_T, 1.7);  // the iron is driven into saturation
  // Residual sequence r_0 = 1, r_k = residual after step k. Quadratic convergence: in the
  // asymptotic range (r_k <= 1e-3, r_{k+1} above the round-off floor 1e-12) the constant
  // C_k = r_{k+1} / r_k^2 stays bounded (a linearly convergent iteration has C_k ~ rho / r_k,
  // unbounded), and the order estimate p_k = log(r_{k+1}/r_k) / log(r_k/r_{k-1}) approaches 2.
  std::vector<double> r{1.0};
  for (const auto& h : s.history) r.push_back(h.residual_after);
  int steps = 0;
  double last_order = 0;
  for (std::size_t k = 1; k + 1 < r.size(); ++k) {
    if (r[k] > 1e-3 || r[k + 1] < 1e-12) continue;
    const double C = r[k + 1] / (r[k] * r[k]);
    last_order = std::log(r[k + 1] / r[k]) / std::log(r[k] / r[k - 1]);
    std::printf("step %zu: r = %.3e -> %.3e, C = %.3g, order estimate %.3f\n", k + 1, r[k], r[k + 1], C, last_order);
    EXPECT_LT(C, 2e3);
    ++steps;
  }
  EXPECT_GE(steps, 2);
  EXPECT_GT(last_order, 1.5);
  // Stopping rule: the iteration error left is far below the discretisation error. One more
  // Newton step from the returned A moves it by less than 1e-9 relative.
  SolverOptions tight;
  tight.newton.rtol_update = 1e-13;
  tight.newton.rtol_residual = 1e-12;
  const Solution t = solve(p.pb, p.m, tight, &s);
  EXPECT_LT(max_rel_diff(t.A, s.A), 1e-9);
}

TEST(Nonlinear, SolutionIndependentOfInitialGuess) {
  const Paper& p = paper(20);
  MagnetostaticSolver sv(p.pb, p.m);
  const Solution ref = sv.solve();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Solution> guesses(4, ref);
  guesses[0].A = 2.0 * ref.A;
  guesses[1].A = -ref.A;
  for (Eigen::Index i = 0; i < ref.A.size(); ++i) guesses[2].A[i] = ref.A[i] * (1 + 0.5 * u(rng));
  // A converged solution at another coil position and current.
  {
    mesh::Problem other = paper_case().model.problem_at(20e-3);
    other.coils[0].current *= -3;
    guesses[3] = solve(other, p.m);
  }
  for (std::size_t g = 0; g < guesses.size(); ++g) {
    const Solution s = sv.solve(&guesses[g]);
    EXPECT_LT(max_rel_diff(s.A, ref.A), 1e-9) << "guess " << g;
    EXPECT_NEAR(s.coenergy_J, ref.coenergy_J, 1e-9 * std::abs(ref.coenergy_J)) << "guess " << g;
  }
}

TEST(Nonlinear, LinearTableReproducesLinearSolver) {
  const Paper& p = paper();
  const double mu_r = 1000;
  mesh::Problem lin = p.pb, tab = p.pb;
  lin.materials["steel_1010"] = test::linear_material("steel_1010", mu_r);
  mesh::MaterialSpec t;
  t.name = "steel_1010";
  t.kind = mesh::MaterialKind::Nonlinear;
  for (int i = 0; i <= 20; ++i) {
    t.bh_B.push_back(i);
    t.bh_H.push_back(i / (common::constants::mu0 * mu_r));
  }
  tab.materials["steel_1010"] = t;
  const Solution a = solve(lin, p.m), b = solve(tab, p.m);
  EXPECT_EQ(a.newton_iterations, 1);
  EXPECT_LE(b.newton_iterations, 3);
  EXPECT_LT(max_rel_diff(b.A, a.A), 1e-10);
  EXPECT_NEAR(b.energy_J, a.energy_J, 1e-10 * std::abs(a.energy_J));
  EXPECT_NEAR(b.coenergy_J, a.coenergy_J, 1e-10 * std::abs(a.coenergy_J));
}

TEST(Nonlinear, IncrementalResponseMatchesFiniteDifferenceOfFluxLinkage) {
  // L_inc = d psi / d I (T2.27), against central differences of two nonlinear solves.
  const Paper& p = paper(10);
  MagnetostaticSolver sv(p.pb, p.m);
  const Solution s = sv.solve();
  const mesh::Coil& coil = p.pb.coils[0];
  const double L_inc = coil_flux_linkage(p.m, sv.coil_quadrature(0), coil, sv.incremental_response(0));
  const double I = coil.current, dI = 1e-3 * I;
  double psi[2];
  for (int k = 0; k < 2; ++k) {
    mesh::Problem q = p.pb;
    q.coils[0].current = I + (k ? dI : -dI);
    MagnetostaticSolver sq(q, p.m);
    SolverOptions o;
    const Solution sk = sq.solve(&s);
    psi[k] = coil_flux_linkage(p.m, sq.coil_quadrature(0), q.coils[0], sk.A);
  }
  const double fd = (psi[1] - psi[0]) / (2 * dI);
  std::printf("L_inc: tangent %.8e H, finite difference %.8e H\n", L_inc, fd);
  EXPECT_NEAR(L_inc, fd, 1e-5 * fd);
  // Frozen permeability (T2.28): secant reluctivity >= ... gives a different L in saturated iron.
  const double L_app = coil_flux_linkage(p.m, sv.coil_quadrature(0), coil, sv.frozen_response(s, 0));
  std::printf("L_app (frozen permeability): %.8e H\n", L_app);
  EXPECT_GT(L_app, 0);
}

TEST(Nonlinear, FrozenResponseOfLinearMaterialsIsTheLinearSolveWithMagnetsOff) {
  const Paper& p = paper();
  mesh::Problem lin = p.pb;
  lin.materials["steel_1010"] = test::linear_material("steel_1010", 800);
  MagnetostaticSolver sv(lin, p.m);
  const Solution op = sv.solve();
  const Eigen::VectorXd frozen = sv.frozen_response(op, 0);
  const Eigen::VectorXd inc = sv.incremental_response(0);
  mesh::Problem off = lin;
  off.materials["ndfeb_n42"].Br = 0;
  off.coils[0].current = 1.0;
  const Solution unit = solve(off, p.m);
  EXPECT_LT(max_rel_diff(frozen, unit.A), 1e-10);
  EXPECT_LT(max_rel_diff(inc, unit.A), 1e-10);
  // Linear: L = 2 W / I^2 with the magnet off.
  const double L = coil_flux_linkage(p.m, sv.coil_quadrature(0), off.coils[0], unit.A);
  EXPECT_NEAR(2 * unit.energy_J, L, 1e-9 * L);
}

TEST(Nonlinear, TwoSolvesOnTwoThreadsAreIdenticalToSerial) {
  const Paper& p = paper();
  mesh::Problem q = paper_case().model.problem_at(0);
  q.coils[0].current *= 2;
  const Solution a = solve(p.pb, p.m), b = solve(q, p.m);
  Solution ta, tb;
  std::thread t1([&] { ta = solve(p.pb, p.m); });
  std::thread t2([&] { tb = solve(q, p.m); });
  t1.join();
  t2.join();
  EXPECT_EQ((ta.A - a.A).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((tb.A - b.A).cwiseAbs().maxCoeff(), 0.0);
}

TEST(Nonlinear, DiagnosticsWhenNewtonDoesNotConverge) {
  const Paper& p = paper();
  SolverOptions o;
  o.newton.max_iterations = 2;
  try {
    solve(p.pb, p.m, o);
    FAIL() << "expected ConvergenceError";
  } catch (const ConvergenceError& e) {
    EXPECT_EQ(e.history().size(), 2u);
    EXPECT_NE(std::string(e.what()).find("no convergence in 2 Newton iterations"), std::string::npos) << e.what();
  }
}

TEST(Nonlinear, InvertedElementIsReported) {
  auto pb = test::make_problem({{"domain", "air", {0, 0.01, 0, 0.01}}});
  pb.finalise("inverted");
  mesh::TriMesh m = mesh::structured_rectangle({0, 0.01, 0, 0.01}, 4, 4);
  std::swap(m.tri[5][1], m.tri[5][2]);
  test::assign_regions(m, pb);
  try {
    solve(pb, m);
    FAIL() << "expected SolverError";
  } catch (const common::SolverError& e) {
    EXPECT_NE(std::string(e.what()).find("element 5"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("inverted"), std::string::npos) << e.what();
  }
}

TEST(Nonlinear, SetSourcesRejectsADifferentProblem) {
  const Paper& p = paper();
  MagnetostaticSolver sv(p.pb, p.m);
  mesh::Problem q = p.pb;
  q.regions[0].material = "air";
  EXPECT_THROW(sv.set_sources(q), common::InputError);
  EXPECT_THROW(sv.incremental_response(0), common::SolverError);  // no solve yet
}

TEST(Nonlinear, CoenergyDerivativeIsTheLorentzForce) {
  // (T2.26): at constant current F_z = dW'/dx (the coil moves along +z by x). Band model: one mesh,
  // the coil window moved by +-h on it (same discretisation for the three solves).
  const double x = 20e-3, h = 0.25e-3;
  mesh::Problem pb = paper_case().model.problem_at(x, mesh::CoilModel::Band);
  const mesh::TriMesh m = mesh::generate_mesh(pb);
  MagnetostaticSolver sv(pb, m);
  const Solution s0 = sv.solve();
  const double F = coil_force_z(m, sv.coil_quadrature(0), sv.problem().coils[0], s0.A);
  double Wc[2];
  for (int k = 0; k < 2; ++k) {
    sv.set_sources(paper_case().model.problem_at(x + (k ? h : -h), mesh::CoilModel::Band));
    Wc[k] = sv.solve(&s0).coenergy_J;
  }
  const double F_vw = (Wc[1] - Wc[0]) / (2 * h);
  std::printf("F_z Lorentz %.6f N, dW'/dx %.6f N\n", F, F_vw);
  EXPECT_NEAR(F_vw, F, 1e-4 * std::abs(F));
}

TEST(Nonlinear, StatusInsteadOfAbortForANonFiniteLoad) {
  // Issue 13: N I = 1e305 A overflows the load vector. Strict mode throws SolverError; with
  // error_on_nonconvergence = false the solve reports a breakdown (not a Newton failure) and a
  // sweep would mark the row status 2.
  mesh::Problem pb = paper_case().model.problem_at(0);
  pb.coils[0].current = 1e305;
  const mesh::TriMesh m = mesh::generate_mesh(pb);
  solver::SolverOptions o;
  EXPECT_THROW(solver::solve(pb, m, o), common::SolverError);
  o.newton.error_on_nonconvergence = false;
  const solver::Solution s = solver::solve(pb, m, o);
  EXPECT_FALSE(s.converged);
  EXPECT_TRUE(s.breakdown);
  EXPECT_NE(s.reason.find("not finite"), std::string::npos) << s.reason;
}

// update_geometry (T3.19's virtual displacements): a solver whose mesh nodes moved (the same
// topology) gives the solution of a new solver on the moved mesh, nonlinear iron and magnet
// included, to the Newton tolerance; the pattern and the symbolic factorisation are kept.
TEST(Nonlinear, UpdateGeometryEqualsAFreshSolverOnTheMovedMesh) {
  const Paper& p = paper();
  mesh::TriMesh moved = p.m;
  SolverOptions o;
  o.newton.rtol_residual = 1e-12;
  o.newton.rtol_update = 1e-10;
  MagnetostaticSolver kept(p.pb, moved, o);
  const Solution s0 = kept.solve();
  // A smooth deformation: z += 0.02 mm sin(pi r / R) with R the mesh's radius (no element inverts).
  double R = 0;
  for (const auto& n : moved.nodes) R = std::max(R, n.x());
  for (auto& n : moved.nodes) n.y() += 2e-5 * std::sin(std::numbers::pi * n.x() / R);
  kept.update_geometry(p.pb);
  const Solution a = kept.solve(&s0);
  const Solution b = MagnetostaticSolver(p.pb, moved, o).solve(&s0);
  EXPECT_LT(max_rel_diff(a.A, b.A), 1e-9);
  EXPECT_NEAR(a.coenergy_J, b.coenergy_J, 1e-12 * b.coenergy_J);
  EXPECT_GT(std::abs(a.coenergy_J - s0.coenergy_J), 1e-9 * s0.coenergy_J);  // the geometry did change
}
