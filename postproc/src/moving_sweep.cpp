// run_moving_sweep: a sweep that moves regions (docs/theory.md (T3.20)).
#include <vca/common/bytes.hpp>
#include <vca/common/error.hpp>
#include <vca/common/item_runner.hpp>
#include <vca/common/log.hpp>
#include <vca/common/parallel.hpp>
#include <vca/common/progress.hpp>
#include <vca/common/units.hpp>
#include <vca/postproc/body_force.hpp>
#include <vca/postproc/evaluate.hpp>
#include <vca/postproc/force.hpp>
#include <vca/postproc/solve_at.hpp>
#include <vca/mesh/mesher.hpp>
#include <vca/postproc/sweep.hpp>
#include <vca/solver/blas_info.hpp>

#include <chrono>
#include <cmath>
#include <limits>

#include <fmt/format.h>

namespace vca::postproc {

namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
}  // namespace

// (T3.20) Every position is its own problem: the moving regions shifted to x (Model::problem_at),
// meshed there, the zero-current field solved, then the field at the current (solve_at(), the
// sequence of a single solve). The moving body is every moving region and moving coil window;
// its force by the weighted stress tensor and the virtual work of a deformed mesh (T3.19), and its
// detent force from the zero-current field. Remeshing (rather than a sliding band) because a
// moving region changes the geometry; CGAL meshes these models in ~10 ms, so the cost per
// position is one mesh, one symbolic factorisation and two (four with virtual work) extra
// solves; and the virtual work by mesh deformation keeps the remeshing noise out of dW'/dx
// (differences of W' between positions with different meshes would be noise, T3.5).
SweepResult run_moving_sweep(const mesh::Model& c, const SweepOptions& options) {
  const auto t_start = Clock::now();
  SweepResult res = sweep_result_of(c, options);  // run_sweep has checked the positions
  const PostprocOptions& po = res.post;
  const std::string& file = c.source;
  if (options.keep_solutions)
    throw common::InputError(file, "sweep.moving", 0,
                             "frames (vca sweep --render) need one fixed mesh; a sweep that moves regions meshes "
                             "every position");
  BodySpec body{"moving", {}};
  for (const auto& r : c.base.regions)
    if (r.moves) body.parts.push_back(r.name);
  for (const auto& cl : c.base.coils)
    if (cl.moves && cl.window) body.parts.push_back(cl.name);
  res.moving = body.parts;

  const PositionSetup setup = position_setup(c, po);
  if (!setup.has_coil) driven_coil(c, po);  // throws: nothing to sweep
  const mesh::Coil& coil0 = c.base.coils[setup.coil];
  res.coil_name = coil0.name;
  res.coil_sign = setup.sign;
  res.coil_model = coil0.window ? "window" : "region";
  if (!options.currents.empty()) res.currents = options.currents;
  else res.currents = {coil0.current};
  for (double I : res.currents) mesh::check_coil_current(coil0, I, file, "sweep.currents_A (or --currents)");

  const unsigned threads = options.threads ? options.threads : (po.threads ? po.threads : common::default_thread_count());
  solver::set_blas_threads(1);
  const std::size_t nx = res.x.size(), nI = res.currents.size();
  res.rows.assign(nx * nI, SweepRow{});
  std::vector<SweepTimings> per_row(nx * nI);
  std::vector<std::shared_ptr<const mesh::TriMesh>> meshes(nx * nI);
  std::vector<std::size_t> dofs(nx * nI, 0);
  std::vector<std::string> linear(nx * nI);
  common::Progress progress(fmt::format("moving sweep {} x {}", nx, nI), options.progress ? nx * nI : 0);
  BodyForceOptions bo;
  bo.band = po.stress_band;
  bo.solver = options.solver;

  const auto run_job = [&](std::size_t job) {
        const std::size_t k = job / nx, i = job % nx;
        const double x = res.x[i], I = res.currents[k];
        SolveAtOptions o;
        o.solver = options.solver;
        o.post = po;
        o.current = I;
        o.throw_on_failure = false;
        const SolveAt at = solve_at(c, x, o);
        SweepRow row = at.row;
        row.x = x;
        per_row[job].mesh = at.zero.t_mesh;
        per_row[job].setup = at.zero.t_setup;
        per_row[job].solve = at.solve_seconds;
        meshes[job] = at.zero.mesh;
        dofs[job] = at.zero.solver ? at.zero.solver->dofs() : 0;
        if (at.zero.solver) linear[job] = at.zero.solver->linear_solver_description();
        if (at.ok()) {
          const auto t0 = Clock::now();
          const ZeroCurrentReference zero{&at.zero.solution, at.setup.coil};
          const BodyForce fb = body_force(at.solver(), at.solution, body, bo, zero);
          if (!fb.valid) common::log::warn("sweep at x = {:.6g} mm: force on the moving body: {}", x / common::units::mm, fb.reason);
          row.F_body = fb.F_stress;
          row.F_body_virtual = fb.F_virtual;
          // With the subtraction the zero-current field pulls on nothing exactly (T3.19): no detent.
          row.F_detent = fb.subtracted ? 0.0 : fb.F_zero_raw;
          row.F_virtual = fb.F_virtual;
          row.K = I != 0 ? (fb.F_stress_raw - fb.F_zero_raw) / I : nan;
          row.kB_exact = nan;  // the moving part is not the coil: d psi_magnet / dx by differences only
          per_row[job].stress = since(t0);
        } else {
          common::log::warn("sweep at x = {:.6g} mm, I = {:.6g} A: {} (row marked, the sweep goes on)",
                            x / common::units::mm, I, row.reason.substr(0, row.reason.find('\n')));
        }
        res.rows[job] = std::move(row);
        progress.tick();
  };
  common::ItemRunner& runner = common::item_runner();
  if (options.distribute && runner.ranks() > 1) {
    // Issue 18: the positions over the ranks (each is independent); rows come back as bytes.
    const std::vector<std::string> bytes = runner.run(
        nx * nI,
        [&](std::size_t job) {
          run_job(job);
          common::ByteWriter w;
          write_row_bytes(w, res.rows[job]);
          return w.take();
        },
        threads, {});
    if (!runner.root()) {
      res.rows.clear();  // rank 0 holds the rows
      return res;
    }
    for (std::size_t job = 0; job < bytes.size(); ++job) {
      common::ByteReader rd(bytes[job]);
      res.rows[job] = read_row_bytes(rd);
    }
    if (!meshes.front()) {
      // The first position ran on another rank: its mesh again here (for sweep.json), ~10 ms.
      mesh::Problem p0 = setup.problem(res.x.front(), 0.0);
      solver::apply_order(options.solver, p0);
      meshes.front() = std::make_shared<mesh::TriMesh>(mesh::generate_mesh(p0));
      const solver::MagnetostaticSolver sv(p0, *meshes.front(), options.solver);
      dofs.front() = sv.dofs();
      linear.front() = sv.linear_solver_description();
    }
  } else {
    common::parallel_for(nx * nI, run_job, threads);
  }
  progress.done();
  res.threads = std::min<unsigned>(threads, static_cast<unsigned>(nx * nI));
  res.blocks = nx * nI;
  res.mesh = meshes.front();
  res.dofs = dofs.front();
  res.linear_solver = linear.front();
  if (!res.mesh) throw common::SolverError(fmt::format("{}: the first position could not be meshed", file));

  // k_B = d psi_magnet / dx by three-point differences over the positions (T3.6, T3.8).
  std::vector<double> psi_m(nx);
  for (std::size_t i = 0; i < nx; ++i) psi_m[i] = res.rows[i].psi_magnet;
  const std::vector<double> kB = derivative_3pt(res.x, psi_m);
  for (std::size_t k = 0; k < nI; ++k)
    for (std::size_t i = 0; i < nx; ++i) res.rows[k * nx + i].kB = kB[i];
  for (const auto& t : per_row) {
    res.timings.mesh += t.mesh;
    res.timings.setup += t.setup;
    res.timings.solve += t.solve;
    res.timings.stress += t.stress;
  }
  if (options.error_estimate)
    common::log::info("sweep error estimate: not available for a sweep that moves regions (each position has its "
                      "own mesh); sweep.json error_estimate is null");
  res.timings.wall = since(t_start);
  return res;
}

}  // namespace vca::postproc
