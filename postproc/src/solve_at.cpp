// solve_at: one position posed, meshed and solved as run_sweep() does it (issue 11.3), and the
// pieces run_sweep() shares with it (driven coil, problem at x, fixed mesh and zero-current field).
#include <vca/postproc/solve_at.hpp>

#include <vca/common/error.hpp>
#include <vca/common/log.hpp>
#include <vca/common/units.hpp>
#include <vca/postproc/evaluate.hpp>
#include <vca/postproc/force.hpp>
#include <vca/solver/coil_quadrature.hpp>

#include <chrono>
#include <cmath>
#include <limits>

#include <fmt/format.h>

namespace vca::postproc {

namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

bool any_region_moves(const mesh::Model& m) {
  for (const auto& r : m.base.regions)
    if (r.moves) return true;
  return false;
}

}  // namespace

std::size_t driven_coil(const mesh::Model& c, const PostprocOptions& po) {
  const auto& coils = c.base.coils;
  if (coils.empty()) throw common::InputError(c.source, "coil", 0, "the case has no coil: nothing to sweep");
  if (!po.coil.empty()) {
    for (std::size_t k = 0; k < coils.size(); ++k)
      if (coils[k].name == po.coil) return k;
    throw common::InputError(c.source, "postproc.coil", 0, fmt::format("no coil named '{}'", po.coil));
  }
  if (c.cvca) return 0;
  for (std::size_t k = 0; k < coils.size(); ++k)
    if (coils[k].moves && coils[k].window) return k;
  return 0;
}

mesh::Problem PositionSetup::problem(double x) const { return model->problem_at(x, coil_model); }

mesh::Problem PositionSetup::problem(double x, double I) const {
  mesh::Problem p = problem(x);
  if (has_coil) p.coils[coil].current = sign * I;
  return p;
}

double PositionSetup::own_current() const {
  if (!has_coil) return 0;
  return model->cvca ? model->cvca->current() : model->base.coils[coil].current;
}

PositionSetup position_setup(const mesh::Model& model, const PostprocOptions& po, bool conforming) {
  PositionSetup s;
  s.model = &model;
  s.has_coil = !model.base.coils.empty();
  if (s.has_coil) s.coil = driven_coil(model, po);
  s.sign = model.cvca ? model.cvca->coil_sign : 1.0;
  s.coil_model = model.cvca && !conforming ? mesh::CoilModel::Band : mesh::CoilModel::Conforming;
  return s;
}

ZeroCurrentField zero_current_field(const PositionSetup& s, double x_mesh, const solver::SolverOptions& so,
                                    const PostprocOptions& po) {
  ZeroCurrentField z;
  z.problem = s.problem(x_mesh, 0.0);  // without a coil: the problem as given
  solver::apply_order(so, z.problem);
  auto t0 = Clock::now();
  z.mesh = std::make_shared<mesh::TriMesh>(mesh::generate_mesh(z.problem, &z.mesh_stats));
  z.t_mesh = since(t0);
  t0 = Clock::now();
  z.solver = std::make_unique<solver::MagnetostaticSolver>(z.problem, *z.mesh, so);
  z.t_setup = since(t0);
  t0 = Clock::now();
  try {
    z.solution = z.solver->solve();
    z.status = solve_status(z.solution);
  } catch (const common::InputError&) {
    throw;
  } catch (const common::SolverError& e) {
    if (so.newton.error_on_nonconvergence) throw;
    z.solution.converged = false;
    z.solution.breakdown = true;
    z.solution.reason = e.what();
    z.status = solve_status(z.solution);
  }
  z.t_solve = since(t0);
  t0 = Clock::now();
  z.analyzer = std::make_unique<SaturationAnalyzer>(*z.solver, po);
  if (s.has_coil) z.free_air = free_air_elements(*z.solver, s.coil);
  z.t_saturation = since(t0);
  return z;
}

std::pair<double, double> magnet_linkage(const mesh::TriMesh& m, const PositionSetup& s, double x,
                                         const Eigen::VectorXd& A_zero) {
  mesh::Coil cl = s.problem(x, 1.0).coils[s.coil];
  cl.current = 1.0;  // +phi, 1 A: coil_force_z is then dF/dI at I = 0
  const solver::CoilQuadrature q = solver::coil_quadrature(m, cl, solver::coil_quadrature_degree(m.order));
  return {s.sign * solver::coil_flux_linkage(m, q, cl, A_zero), s.sign * solver::coil_force_z(m, q, cl, A_zero)};
}

SolveAt solve_at(const mesh::Model& model, double x, const SolveAtOptions& options) {
  const auto t_start = Clock::now();
  model.check_position(x, "x");
  SolveAt r;
  r.x = x;
  r.setup = position_setup(model, options.post, options.conforming);
  const bool fixed_mesh = !options.conforming && !any_region_moves(model) && r.setup.has_coil;
  r.mesh_x = fixed_mesh && options.mesh_x ? *options.mesh_x : x;
  if (r.mesh_x != x) model.check_position(r.mesh_x, "mesh_x");
  solver::SolverOptions so = options.solver;
  if (!options.throw_on_failure) so.newton.error_on_nonconvergence = false;
  const auto failed = [&](int status, const std::string& reason) {
    r.row = failed_row(x, r.row.I, status, reason);
    common::log::warn("solve at x = {:.6g} mm: {}", x / common::units::mm, reason.substr(0, reason.find('\n')));
  };
  const auto solve = [&](solver::MagnetostaticSolver& sv, const solver::Solution* start, solver::Solution& out) -> int {
    try {
      out = sv.solve(start);
    } catch (const common::InputError&) {
      throw;
    } catch (const common::SolverError& e) {
      if (options.throw_on_failure) throw;
      out.converged = false;
      out.breakdown = true;
      out.reason = e.what();
    }
    return solve_status(out);
  };

  // The fixed mesh and the zero-current field (run_sweep's first stage). A failure of the
  // zero-current solve is reported like one of the solve at x. Without a coil: the problem as given.
  r.zero = zero_current_field(r.setup, r.setup.has_coil ? r.mesh_x : x, so, options.post);
  if (r.zero.status != 0) {
    r.problem = r.zero.problem;
    r.solution = r.zero.solution;
    failed(r.zero.status, (r.setup.has_coil ? "the field with the coil's current zero: " : "") + r.zero.solution.reason);
    r.solve_seconds = since(t_start);
    return r;
  }
  const mesh::TriMesh& m = *r.zero.mesh;

  if (!r.setup.has_coil) {
    // Nothing driven: the zero-current field is the field.
    r.problem = r.zero.problem;
    r.solution = r.zero.solution;
    r.row = failed_row(x, 0.0, 0, "");  // only energies and saturation apply without a coil
    r.row.newton_iterations = r.solution.newton_iterations;
    r.row.energy = r.solution.energy_J;
    r.row.coenergy = r.solution.coenergy_J;
    r.row.sat = r.zero.analyzer->analyze(r.solution.A);
    r.row.I = 0;
    r.solve_seconds = since(t_start);
    return r;
  }

  // The solve at x: a solver built from the zero-current problem (as a sweep worker), the
  // sources at x, started from the zero-current field (as the first position of a sweep block).
  const double I = options.current ? *options.current : r.setup.own_current();
  r.problem = r.setup.problem(x, I);
  solver::apply_order(so, r.problem);
  r.solver_at = std::make_unique<solver::MagnetostaticSolver>(r.zero.problem, m, so);
  r.solver_at->set_sources(r.problem);
  const int st = solve(*r.solver_at, &r.zero.solution, r.solution);
  const auto [psi_m, kB_exact] = magnet_linkage(m, r.setup, x, r.zero.solution.A);
  if (st != 0) {
    failed(st, r.solution.reason);
    r.row.I = I;
    r.row.newton_iterations = static_cast<int>(r.solution.history.size());
  } else {
    r.row = evaluate_row(*r.solver_at, r.solution, r.zero.solution.A, r.setup.coil, r.setup.sign, *r.zero.analyzer,
                         r.zero.free_air, options.post);
    r.row.x = x;
    r.row.F_virtual = nan;  // (T3.5) needs neighbouring positions
    r.row.kB = nan;         // (T3.8) likewise; kB_exact below is the exact derivative
    if (r.row.I == 0) r.row.K = kB_exact;  // (T3.8), as run_sweep
  }
  r.row.psi_magnet = psi_m;
  r.row.kB_exact = kB_exact;
  r.solve_seconds = since(t_start);
  return r;
}

}  // namespace vca::postproc
