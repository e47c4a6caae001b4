#include <vca/solver/magnetostatic_solver.hpp>

#include <vca/common/constants.hpp>
#include <vca/common/error.hpp>
#include <vca/common/log.hpp>
#include <vca/solver/element_kernels.hpp>
#include <vca/solver/shape.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include "assembler.hpp"
#include "dof_map.hpp"

namespace vca::solver {

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
}  // namespace

struct MagnetostaticSolver::Impl {
  mesh::Problem problem;
  const mesh::TriMesh& mesh;
  SolverOptions options;
  std::vector<MaterialLaw> laws;
  GeometryCache geo;
  DofMap dofs;
  Assembler assembler;
  SparseCholesky chol;
  std::unique_ptr<SparseCholesky> chol_frozen;
  Eigen::VectorXd frozen_A;  // operating point of the frozen factor
  std::vector<double> values;
  Eigen::VectorXd g;         // boundary values (nodal)
  Eigen::VectorXd F_magnet;  // remanence load (nodal)
  Eigen::VectorXd F_body;
  std::vector<Eigen::VectorXd> F_coil_unit;
  std::vector<CoilQuadrature> coil_q;
  std::function<double(double, double)> body;
  bool factor_valid = false;
  SolveTimings timings;
  // Work vectors (no allocation inside Newton callbacks after the first call).
  mutable Eigen::VectorXd A_full, f_int;

  Impl(const mesh::Problem& pb, const mesh::TriMesh& m, const SolverOptions& opt)
      : problem(pb), mesh(m), options(opt), laws(build_material_laws(pb, m, pb.name)),
        geo(m, triangle_rule(effective_quadrature_degree(opt, m.order))), dofs(build_dof_map(m)),
        assembler(m, laws, geo, dofs), chol(opt.factorization) {
    if (m.order != 1 && m.order != 2) throw common::SolverError(fmt::format("mesh order {} is not 1 or 2", m.order));
    if (geo.rule().degree < 2 * m.order - 1)
      throw common::InputError(pb.name, "solver.quadrature_degree", 0,
                       fmt::format("degree {} is too low for P{} elements (need >= {}; default {})", geo.rule().degree,
                                   m.order, 2 * m.order - 1, m.order == 1 ? 2 : 4));
    if (m.tri_region.size() != m.tri.size()) throw common::SolverError("mesh: tri_region size differs from tri");
    if (dofs.num_free() == 0) throw common::SolverError("mesh has no free unknowns (every node is constrained)");
    if (pb.boundary.kind == mesh::BoundaryKind::Open && !m.shell.present)
      throw common::InputError(pb.name, "boundary", 0, "open boundary requested but the mesh has no shell region");
    F_magnet = assembler.magnet_load();
    F_body = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m.nodes.size()));
    update_sources();
    chol.analyze(assembler.n(), assembler.colptr(), assembler.rowind());
  }

  void update_sources() {
    g = Eigen::Map<const Eigen::VectorXd>(boundary_values(mesh, dofs, problem.boundary).data(),
                                          static_cast<Eigen::Index>(mesh.nodes.size()));
    coil_q.clear();
    F_coil_unit.clear();
    const int degree = coil_quadrature_degree(mesh.order);
    for (const mesh::Coil& c : problem.coils) {
      coil_q.push_back(vca::solver::coil_quadrature(mesh, c, degree));
      const CoilQuadrature& q = coil_q.back();
      const double area = c.area > 0 ? c.area : q.area;
      if (!(area > 0) || q.points.empty())
        throw common::InputError(problem.name, fmt::format("coil '{}'", c.name), 0, "coil covers no element of the mesh");
      // (T2.19): F_i = N / A_c int_coil phi_i dV per unit current.
      Eigen::VectorXd F = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(mesh.nodes.size()));
      int nodes[max_nodes] = {};
      for (const CoilPoint& p : q.points) {
        const int nb = element_nodes(mesh, p.at.element, nodes);
        const ShapeValues s = shape_functions(mesh.order, p.at.xi, p.at.eta);
        for (int k = 0; k < nb; ++k) F[nodes[k]] += c.turns / area * p.dV * s.N[static_cast<std::size_t>(k)];
      }
      F_coil_unit.push_back(std::move(F));
    }
  }

  Eigen::VectorXd total_load() const {
    Eigen::VectorXd F = F_magnet + F_body;
    for (std::size_t c = 0; c < problem.coils.size(); ++c) F += problem.coils[c].current * F_coil_unit[c];
    return F;
  }

  void expand(const Eigen::VectorXd& x, Eigen::VectorXd& A) const {
    A = g;
    for (std::size_t k = 0; k < dofs.node.size(); ++k) A[dofs.node[k]] = x[static_cast<Eigen::Index>(k)];
  }

  std::string describe_dof(int col) const {
    if (col < 0 || static_cast<std::size_t>(col) >= dofs.node.size()) return "unknown location";
    const auto node = static_cast<std::size_t>(dofs.node[static_cast<std::size_t>(col)]);
    const mesh::Point& p = mesh.nodes[node];
    // A region touching this node.
    std::string region = "?";
    for (std::size_t t = 0; t < mesh.num_triangles() && region == "?"; ++t) {
      int nd[max_nodes] = {};
      const int nb = element_nodes(mesh, t, nd);
      for (int k = 0; k < nb; ++k)
        if (static_cast<std::size_t>(nd[k]) == node) region = mesh.regions[static_cast<std::size_t>(mesh.tri_region[t])].name;
    }
    return fmt::format("unknown {} = node {} at r = {:.6g} mm, z = {:.6g} mm, region '{}'", col, node, p.x() * 1e3,
                       p.y() * 1e3, region);
  }
};

MagnetostaticSolver::MagnetostaticSolver(const mesh::Problem& problem, const mesh::TriMesh& mesh,
                                         const SolverOptions& options) {
  const auto t0 = Clock::now();
  impl_ = std::make_unique<Impl>(problem, mesh, options);
  impl_->timings.setup = seconds_since(t0);
}
MagnetostaticSolver::~MagnetostaticSolver() = default;
MagnetostaticSolver::MagnetostaticSolver(MagnetostaticSolver&&) noexcept = default;
MagnetostaticSolver& MagnetostaticSolver::operator=(MagnetostaticSolver&&) noexcept = default;

void MagnetostaticSolver::set_sources(const mesh::Problem& pb) {
  Impl& m = *impl_;
  const auto fail = [&](const std::string& what) {
    throw common::InputError(pb.name, "set_sources", 0, fmt::format("problem differs from the solver's: {}", what));
  };
  if (pb.regions.size() != m.problem.regions.size()) fail("number of regions");
  for (std::size_t i = 0; i < pb.regions.size(); ++i)
    if (pb.regions[i].name != m.problem.regions[i].name || pb.regions[i].material != m.problem.regions[i].material)
      fail(fmt::format("region {} ('{}')", i, pb.regions[i].name));
  if (pb.coils.size() != m.problem.coils.size()) fail("number of coils");
  for (std::size_t c = 0; c < pb.coils.size(); ++c)
    if (pb.coils[c].region != m.problem.coils[c].region) fail(fmt::format("region of coil '{}'", pb.coils[c].name));
  if (pb.magnets.size() != m.problem.magnets.size()) fail("number of magnets");
  for (std::size_t i = 0; i < pb.magnets.size(); ++i)
    if (pb.magnets[i].region != m.problem.magnets[i].region || pb.magnets[i].direction != m.problem.magnets[i].direction)
      fail("magnets");
  if (pb.boundary.kind != m.problem.boundary.kind) fail("boundary kind");
  m.problem.coils = pb.coils;
  m.problem.boundary.B0 = pb.boundary.B0;
  m.update_sources();
  m.factor_valid = false;
}

void MagnetostaticSolver::update_geometry(const mesh::Problem& pb) {
  Impl& m = *impl_;
  m.geo = GeometryCache(m.mesh, m.geo.rule());  // the assembler reads it through its reference
  m.assembler.refresh_linear_elements();
  m.F_magnet = m.assembler.magnet_load();
  m.frozen_A.resize(0);  // the frozen factor belongs to the old geometry
  set_sources(pb);       // coil quadratures, loads and boundary values on the new geometry
  if (m.body) set_body_source(m.body);
}

void MagnetostaticSolver::set_body_source(std::function<double(double, double)> f) {
  Impl& m = *impl_;
  m.body = std::move(f);
  m.F_body.setZero();
  if (!m.body) return;
  // (T2.12) F_i += int f phi_i dV with the element rule.
  int nodes[max_nodes] = {};
  for (std::size_t t = 0; t < m.mesh.num_triangles(); ++t) {
    const ElementGeometry g = m.geo.element(t);
    element_nodes(m.mesh, t, nodes);
    for (int q = 0; q < g.nq; ++q) {
      const double fq = m.body(g.r[q], g.z[q]) * g.dV[q];
      for (int i = 0; i < g.nb; ++i) m.F_body[nodes[i]] += fq * g.N[q * g.nb + i];
    }
  }
  m.factor_valid = false;
}

Solution MagnetostaticSolver::solve(const Solution* initial_guess) {
  Impl& m = *impl_;
  SolveTimings& tm = m.timings;
  tm.assembly = tm.factorization = tm.solve = tm.post = 0;
  tm.factorizations = tm.residual_evaluations = 0;
  m.factor_valid = false;
  const std::size_t n = m.dofs.num_free();
  const Eigen::VectorXd F = m.total_load();

  NewtonSystem sys;
  sys.linear = m.assembler.all_linear();
  Eigen::VectorXd& A = m.A_full;
  Eigen::VectorXd& f = m.f_int;
  sys.residual = [&](const Eigen::VectorXd& x, Eigen::VectorXd& r) {
    const auto t0 = Clock::now();
    m.expand(x, A);
    m.assembler.internal_force(A, f);
    r.resize(static_cast<Eigen::Index>(n));
    for (std::size_t k = 0; k < n; ++k) {
      const int node = m.dofs.node[k];
      r[static_cast<Eigen::Index>(k)] = f[node] - F[node];
    }
    ++tm.residual_evaluations;
    tm.assembly += seconds_since(t0);
  };
  sys.factorize = [&](const Eigen::VectorXd& x, int iteration) {
    auto t0 = Clock::now();
    m.expand(x, A);
    m.assembler.jacobian(A, m.values);
    tm.assembly += seconds_since(t0);
    t0 = Clock::now();
    const FactorStatus st = m.chol.factorize(m.values.data());
    ++tm.factorizations;
    tm.factorization += seconds_since(t0);
    if (!st.ok) {
      m.factor_valid = false;
      throw common::SolverError(fmt::format(
          "Newton iteration {}: the Jacobian is {} ({}; CHOLMOD at {}). For a monotone B-H curve and positive "
          "mu_r this cannot happen: check the materials (negative or zero permeability?) and the mesh",
          iteration, st.not_positive_definite ? "not positive definite" : "not factorisable", st.message,
          m.describe_dof(st.column)));
    }
    m.factor_valid = true;
  };
  sys.solve = [&](const Eigen::VectorXd& b, Eigen::VectorXd& dx) {
    const auto t0 = Clock::now();
    dx.resize(b.size());
    m.chol.solve(b.data(), dx.data());
    tm.solve += seconds_since(t0);
  };

  // Residual scale (T2.25): |R| at the lifting (free unknowns zero) = the load seen by the system.
  Eigen::VectorXd x = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n));
  Eigen::VectorXd r0;
  sys.residual(x, r0);
  const double scale = r0.norm();
  const bool strict = m.options.newton.error_on_nonconvergence;

  Solution sol;
  sol.order = m.mesh.order;
  sol.quadrature_degree = m.geo.rule().degree;
  sol.dofs = n;
  if (initial_guess) {
    if (initial_guess->A.size() != static_cast<Eigen::Index>(m.mesh.nodes.size()))
      throw common::SolverError(fmt::format("initial guess has {} nodal values, the mesh has {} nodes",
                                    initial_guess->A.size(), m.mesh.nodes.size()));
    for (std::size_t k = 0; k < n; ++k) x[static_cast<Eigen::Index>(k)] = initial_guess->A[m.dofs.node[k]];
  }
  if (!std::isfinite(scale)) {
    // J or N so large that the load overflows: no answer exists in double precision.
    const std::string why = fmt::format("the load vector is not finite (|F| = {}): a current density or turn "
                                        "count beyond the range of double precision", scale);
    if (strict) throw common::SolverError("magnetostatic solve: " + why);
    sol.converged = false;
    sol.breakdown = true;
    sol.reason = why;
    sol.A = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m.mesh.nodes.size()));
    return sol;
  }
  if (!(scale > 0)) {
    // No load at all: A = the boundary values is the solution (zero field or the imposed one).
    // The Jacobian there is still factorised, so that incremental_response() works (L at I = 0).
    x.setZero();
    sys.factorize(x, 0);
    m.expand(x, sol.A);
    const auto t0 = Clock::now();
    evaluate_energies(sol.A, sol);
    tm.post = seconds_since(t0);
    return sol;
  }
  NewtonResult res;
  bool breakdown = false;
  try {
    res = newton_solve(sys, x, scale, m.options.newton);
  } catch (const common::InputError&) {
    throw;
  } catch (const common::SolverError& e) {
    if (strict) throw;
    // Not factorisable (T2.23): report, with the last iterate.
    res.converged = false;
    res.reason = e.what();
    breakdown = true;
  }
  common::log::debug("newton ({} unknowns, {}):\n{}", n, res.converged ? "converged" : "NOT converged",
             format_history(res.history));
  if (!res.converged && strict)
    throw ConvergenceError(fmt::format("magnetostatic solve ({} unknowns): {}\n{}", n, res.reason,
                                       format_history(res.history)),
                           res.history);
  sol.converged = res.converged;
  sol.breakdown = breakdown;
  if (!res.converged) sol.reason = res.reason;
  m.expand(x, sol.A);
  sol.history = res.history;
  sol.newton_iterations = static_cast<int>(res.history.size());
  sol.final_residual = res.final_residual;
  const auto t0 = Clock::now();
  evaluate_energies(sol.A, sol);
  tm.post = seconds_since(t0);
  return sol;
}

// (T2.26): W = int w dV, W' = int (B.H - w) dV; nu per element = volume average of |H|/|B|.
void MagnetostaticSolver::evaluate_energies(const Eigen::VectorXd& A, Solution& out) const {
  const Impl& m = *impl_;
  const std::size_t ne = m.mesh.num_triangles();
  out.nu_element.assign(ne, 0.0);
  out.mu_r_element.assign(ne, 0.0);
  double W = 0, Wc = 0, Bmax = 0;
  int nodes[max_nodes] = {};
  double a[max_nodes];
  for (std::size_t t = 0; t < ne; ++t) {
    const MaterialLaw& law = m.laws[static_cast<std::size_t>(m.mesh.tri_region[t])];
    const ElementGeometry g = m.geo.element(t);
    element_nodes(m.mesh, t, nodes);
    for (int k = 0; k < g.nb; ++k) a[k] = A[nodes[k]];
    double nu_sum = 0, vol = 0;
    for (int q = 0; q < g.nq; ++q) {
      const Eigen::Vector2d B = flux_density_qp(g, a, q);
      const Constitutive c = evaluate(law, B, g.r[q], g.z[q]);
      W += g.dV[q] * c.w;
      Wc += g.dV[q] * (B.dot(c.H) - c.w);
      nu_sum += g.dV[q] * c.nu_secant;
      vol += g.dV[q];
      if (law.iron) Bmax = std::max(Bmax, B.norm());
    }
    out.nu_element[t] = nu_sum / vol;
    out.mu_r_element[t] = common::constants::nu0 / out.nu_element[t];
  }
  out.energy_J = W;
  out.coenergy_J = Wc;
  out.B_max_iron_T = Bmax;
}

Eigen::VectorXd MagnetostaticSolver::solve_tangent(const Eigen::VectorXd& b) {
  Impl& m = *impl_;
  if (!m.factor_valid)
    throw common::SolverError("solve_tangent: no Jacobian factor of a successful solve is in hand (call solve() first)");
  const std::size_t n = m.dofs.num_free();
  Eigen::VectorXd bf(static_cast<Eigen::Index>(n)), x(static_cast<Eigen::Index>(n));
  for (std::size_t k = 0; k < n; ++k) bf[static_cast<Eigen::Index>(k)] = b[m.dofs.node[k]];
  const auto t0 = Clock::now();
  m.chol.solve(bf.data(), x.data());
  m.timings.solve += seconds_since(t0);
  Eigen::VectorXd out = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m.mesh.nodes.size()));
  for (std::size_t k = 0; k < n; ++k) out[m.dofs.node[k]] = x[static_cast<Eigen::Index>(k)];
  return out;
}

// (T2.27): K_t dA/dI = dF/dI.
Eigen::VectorXd MagnetostaticSolver::incremental_response(std::size_t coil) {
  return solve_tangent(coil_unit_load(coil));
}

// (T2.28): K(nu_frozen) A = F_coil(1 A), homogeneous boundary values, no remanence.
Eigen::VectorXd MagnetostaticSolver::frozen_response(const Solution& op, std::size_t coil) {
  Impl& m = *impl_;
  if (op.A.size() != static_cast<Eigen::Index>(m.mesh.nodes.size()))
    throw common::SolverError("frozen_response: the operating point does not belong to this mesh");
  const Eigen::VectorXd& b = coil_unit_load(coil);
  if (!m.chol_frozen) {
    m.chol_frozen = std::make_unique<SparseCholesky>(m.options.factorization);
    m.chol_frozen->analyze(m.assembler.n(), m.assembler.colptr(), m.assembler.rowind());
  }
  if (m.frozen_A.size() != op.A.size() || m.frozen_A != op.A || !m.chol_frozen->factorized()) {
    const std::size_t ne = m.mesh.num_triangles();
    const auto nq = static_cast<std::size_t>(m.geo.nq());
    std::vector<double> nu_q(ne * nq, 0.0);
    int nodes[max_nodes] = {};
    double a[max_nodes];
    for (std::size_t t = 0; t < ne; ++t) {
      const MaterialLaw& law = m.laws[static_cast<std::size_t>(m.mesh.tri_region[t])];
      if (law.linear()) continue;
      const ElementGeometry g = m.geo.element(t);
      element_nodes(m.mesh, t, nodes);
      for (int k = 0; k < g.nb; ++k) a[k] = op.A[nodes[k]];
      for (int q = 0; q < g.nq; ++q)
        nu_q[t * nq + static_cast<std::size_t>(q)] = law.curve->eval(flux_density_qp(g, a, q).squaredNorm()).nu;
    }
    std::vector<double> values;
    auto t0 = Clock::now();
    m.assembler.frozen_matrix(nu_q, values);
    m.timings.assembly += seconds_since(t0);
    t0 = Clock::now();
    const FactorStatus st = m.chol_frozen->factorize(values.data());
    m.timings.factorization += seconds_since(t0);
    if (!st.ok) throw common::SolverError(fmt::format("frozen-permeability matrix: {} ({})", st.message, m.describe_dof(st.column)));
    m.frozen_A = op.A;
  }
  const std::size_t n = m.dofs.num_free();
  Eigen::VectorXd bf(static_cast<Eigen::Index>(n)), x(static_cast<Eigen::Index>(n));
  for (std::size_t k = 0; k < n; ++k) bf[static_cast<Eigen::Index>(k)] = b[m.dofs.node[k]];
  m.chol_frozen->solve(bf.data(), x.data());
  Eigen::VectorXd out = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m.mesh.nodes.size()));
  for (std::size_t k = 0; k < n; ++k) out[m.dofs.node[k]] = x[static_cast<Eigen::Index>(k)];
  return out;
}

const Eigen::VectorXd& MagnetostaticSolver::coil_unit_load(std::size_t coil) const {
  if (coil >= impl_->F_coil_unit.size())
    throw std::out_of_range(fmt::format("coil index {} (the problem has {} coils)", coil, impl_->F_coil_unit.size()));
  return impl_->F_coil_unit[coil];
}
const CoilQuadrature& MagnetostaticSolver::coil_quadrature(std::size_t coil) const {
  if (coil >= impl_->coil_q.size())
    throw std::out_of_range(fmt::format("coil index {} (the problem has {} coils)", coil, impl_->coil_q.size()));
  return impl_->coil_q[coil];
}
const mesh::Problem& MagnetostaticSolver::problem() const { return impl_->problem; }
const mesh::TriMesh& MagnetostaticSolver::mesh() const { return impl_->mesh; }
const std::vector<MaterialLaw>& MagnetostaticSolver::laws() const { return impl_->laws; }
const GeometryCache& MagnetostaticSolver::geometry() const { return impl_->geo; }
std::size_t MagnetostaticSolver::dofs() const { return impl_->dofs.num_free(); }
const std::vector<int>& MagnetostaticSolver::dof_of_node() const { return impl_->dofs.dof; }
const SolveTimings& MagnetostaticSolver::timings() const { return impl_->timings; }
std::string MagnetostaticSolver::linear_solver_description() const { return impl_->chol.describe(); }

Solution solve(const mesh::Problem& problem, const mesh::TriMesh& mesh, const SolverOptions& options,
               const Solution* initial_guess) {
  MagnetostaticSolver s(problem, mesh, options);
  return s.solve(initial_guess);
}

}  // namespace vca::solver
