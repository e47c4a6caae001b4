// run_sweep: the K(x)/L(x) sweep (docs/theory.md (T3.15)).
#include <vca/postproc/sweep.hpp>

#include <vca/common/error.hpp>
#include <vca/common/item_runner.hpp>
#include <vca/common/log.hpp>
#include <vca/common/parallel.hpp>
#include <vca/common/progress.hpp>
#include <vca/common/units.hpp>
#include <vca/mesh/mesher.hpp>
#include <vca/postproc/evaluate.hpp>
#include <vca/postproc/force.hpp>
#include <vca/postproc/nodal_field.hpp>
#include <vca/postproc/solve_at.hpp>
#include <vca/solver/blas_info.hpp>
#include <vca/solver/coil_quadrature.hpp>
#include <vca/solver/magnetostatic_solver.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <tuple>

#include <fmt/format.h>

namespace vca::postproc {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

/// One solver per worker thread, handed out to blocks of positions.
struct Worker {
  std::unique_ptr<solver::MagnetostaticSolver> sv;
  SweepTimings t;
};
class WorkerPool {
 public:
  WorkerPool(const mesh::Problem& p0, const mesh::TriMesh& m, const solver::SolverOptions& so)
      : p0_(p0), mesh_(m), so_(so) {}
  Worker* acquire() {
    {
      std::lock_guard lock(mutex_);
      if (!free_.empty()) {
        Worker* w = free_.back();
        free_.pop_back();
        return w;
      }
    }
    auto w = std::make_unique<Worker>();
    const auto t0 = Clock::now();
    w->sv = std::make_unique<solver::MagnetostaticSolver>(p0_, mesh_, so_);
    w->t.setup += since(t0);
    std::lock_guard lock(mutex_);
    all_.push_back(std::move(w));
    return all_.back().get();
  }
  void release(Worker* w) {
    std::lock_guard lock(mutex_);
    free_.push_back(w);
  }
  const std::vector<std::unique_ptr<Worker>>& all() const { return all_; }

 private:
  const mesh::Problem& p0_;
  const mesh::TriMesh& mesh_;
  const solver::SolverOptions& so_;
  std::mutex mutex_;
  std::vector<Worker*> free_;
  std::vector<std::unique_ptr<Worker>> all_;
};

std::string first_line(const std::string& s) { return s.substr(0, s.find('\n')); }

std::string where(double x, double I) { return fmt::format("sweep at x = {:.6g} mm, I = {:.6g} A", x / common::units::mm, I); }

}  // namespace

SweepRow evaluate_row(solver::MagnetostaticSolver& sv, const solver::Solution& s, const Eigen::VectorXd& A_zero,
                      std::size_t coil, double sign, const SaturationAnalyzer& sat, const std::vector<char>& free_air,
                      const PostprocOptions& po, RowTimings* timings) {
  const mesh::TriMesh& m = sv.mesh();
  SweepRow row;
  const mesh::Coil& cl = sv.problem().coils[coil];
  row.I = sign * cl.current;
  row.newton_iterations = s.newton_iterations;
  row.energy = s.energy_J;
  row.coenergy = s.coenergy_J;
  const solver::CoilQuadrature& q = sv.coil_quadrature(coil);
  // (T3.1), (T3.7)
  row.F_lorentz = solver::coil_force_z(m, q, cl, s.A);
  row.psi = sign * solver::coil_flux_linkage(m, q, cl, s.A);
  // (T3.2)-(T3.4): the weighted stress tensor of the field minus that of the zero-current field
  // (whose exact value, the force on a current-free air-like body, is zero).
  auto t0 = Clock::now();
  const StressWeight wgt = stress_weight(m, covered_elements(m, q), free_air, po.stress_band);
  if (!wgt.valid) common::log::debug("stress tensor: {}", wgt.reason);
  row.F_stress_raw = stress_tensor_force_z(m, sv.geometry(), wgt, s.A);
  row.F_stress = row.F_stress_raw - stress_tensor_force_z(m, sv.geometry(), wgt, A_zero);
  if (timings) timings->stress += since(t0);
  // (T3.9): L_inc with the Newton factor in hand (T2.27), L_app frozen (T2.28).
  t0 = Clock::now();
  row.L_inc = solver::coil_flux_linkage(m, q, cl, sv.incremental_response(coil));
  row.L_app = po.apparent_inductance ? solver::coil_flux_linkage(m, q, cl, sv.frozen_response(s, coil))
                                     : std::numeric_limits<double>::quiet_NaN();
  if (timings) timings->inductance += since(t0);
  t0 = Clock::now();
  row.sat = sat.analyze(s.A);
  if (timings) timings->saturation += since(t0);
  row.K = row.I != 0 ? row.F_lorentz / row.I : std::numeric_limits<double>::quiet_NaN();
  return row;
}

SweepRow failed_row(double x, double I, int status, const std::string& reason) {
  SweepRow r;
  r.x = x;
  r.I = I;
  r.status = status;
  r.reason = reason;
  for (double* v : {&r.F_lorentz, &r.F_stress, &r.F_stress_raw, &r.F_virtual, &r.K, &r.psi, &r.psi_magnet, &r.L_inc,
                    &r.L_app, &r.kB, &r.kB_exact, &r.coenergy, &r.energy})
    *v = nan;
  r.sat.B_max_iron_T = r.sat.B_avg_max_iron_T = r.sat.sat_fraction = r.sat.Bm_min_T = r.sat.Hm_min_A_per_m = nan;
  r.sat.sat_region_fraction = nan;
  return r;
}

// (T3.15) Fixed mesh, fixed blocks of positions, warm starts within a block, every block started
// from the solution with the coil's current zero, so that the result of each position depends on
// its block only, never on the number of threads, the scheduling or (with distribute, issue 18)
// the rank that solved it.
SweepResult sweep_result_of(const mesh::Model& c, const SweepOptions& options) {
  SweepResult res;
  res.case_name = c.name;
  res.case_file = c.source;
  res.post = options.post;
  res.solver_options = options.solver;
  res.x = options.x;
  return res;
}

SweepResult run_sweep(const mesh::Model& c, const SweepOptions& options) {
  const auto t_start = Clock::now();
  SweepResult res = sweep_result_of(c, options);
  const PostprocOptions& po = res.post;
  const std::string& file = c.source;

  if (res.x.empty()) throw common::InputError(file, "sweep", 0, "no positions to sweep");
  for (std::size_t i = 1; i < res.x.size(); ++i)
    if (!(res.x[i] > res.x[i - 1]))
      throw common::InputError(file, "sweep.x_mm", 0,
                       fmt::format("positions must be strictly increasing ({} mm after {} mm)", res.x[i] / common::units::mm,
                                   res.x[i - 1] / common::units::mm));
  for (double x : res.x) c.check_position(x, "sweep");
  // Positions closer than 1e-4 of the model's height give no usable difference quotient
  // (F_virtual = -dW/dx is then round-off and mesh noise divided by a tiny dx).
  {
    const mesh::Box mb = c.base.model_box();
    const double dx_min = min_relative_spacing * (mb.z1 - mb.z0);
    for (std::size_t i = 1; i < res.x.size(); ++i)
      if (res.x[i] - res.x[i - 1] < dx_min)
        throw common::InputError(file, "sweep.x_mm", 0,
                                 fmt::format("positions {} mm and {} mm are {:.3g} mm apart, closer than the smallest "
                                             "spacing {:.3g} mm ({:g} of the model's height)",
                                             res.x[i - 1] / common::units::mm, res.x[i] / common::units::mm,
                                             (res.x[i] - res.x[i - 1]) / common::units::mm, dx_min / common::units::mm,
                                             min_relative_spacing));
  }
  // Regions that move change the geometry: a mesh per position (T3.20).
  for (const auto& r : c.base.regions)
    if (r.moves) return run_moving_sweep(c, options);

  if (options.distribute && options.keep_solutions && common::item_runner().ranks() > 1)
    throw common::InputError("", "--render", 0, "the frames need every position's field on one rank: run vca sweep "
                                                "--render without mpirun");
  const PositionSetup setup = position_setup(c, po);
  if (!setup.has_coil) driven_coil(c, po);  // throws: nothing to sweep
  const mesh::Coil& coil0 = c.base.coils[setup.coil];
  res.coil_name = coil0.name;
  res.coil_sign = setup.sign;
  res.coil_model = c.cvca ? "band" : (coil0.window ? "window" : "region");
  if (!c.cvca && res.x.size() > 1 && !(coil0.moves && coil0.window))
    throw common::InputError(file, fmt::format("coil '{}'", coil0.name), 0,
                     "several sweep positions but the driven coil does not move (needs window_mm and moves = true)");

  if (!options.currents.empty()) res.currents = options.currents;
  else res.currents = {c.cvca ? c.cvca->current() : coil0.current};
  for (double I : res.currents) mesh::check_coil_current(coil0, I, file, "sweep.currents_A (or --currents)");

  const unsigned threads_req = options.threads ? options.threads : (po.threads ? po.threads : common::default_thread_count());
  // One solve per core: OpenBLAS threads would oversubscribe the cores and make supernodal
  // factors depend on the thread split; the default simplicial factorisation uses no BLAS.
  solver::set_blas_threads(1);

  // --- The fixed mesh and the field with the coil's own current zero (magnets, other coils on):
  // zero_current_field(), shared with solve_at().
  ZeroCurrentField zero;
  try {
    zero = zero_current_field(setup, res.x.front(), res.solver_options, po);
  } catch (const solver::ConvergenceError& e) {
    throw solver::ConvergenceError(fmt::format("{} (coil current zero): {}", where(res.x.front(), 0.0), e.what()),
                                   e.history());
  }
  res.timings.mesh = zero.t_mesh;
  res.timings.setup += zero.t_setup;
  res.timings.magnet_solve = zero.t_solve;
  res.timings.saturation += zero.t_saturation;
  res.mesh = zero.mesh;
  const mesh::TriMesh& m = *zero.mesh;
  const mesh::Problem& p0 = zero.problem;
  const solver::Solution& sol0 = zero.solution;
  res.A_magnet = sol0.A;
  res.dofs = zero.solver->dofs();
  res.linear_solver = zero.solver->linear_solver_description();
  const SaturationAnalyzer& analyzer = *zero.analyzer;  // mesh-only data; zero.solver is not used by the workers
  const std::vector<char>& free_air = zero.free_air;

  const std::size_t nx = res.x.size(), nI = res.currents.size();

  // --- psi_magnet(x) and its exact derivative (T3.7), (T3.8) on the zero-current field.
  std::vector<double> psi_m(nx), kB_exact(nx);
  common::parallel_for(
      nx, [&](std::size_t i) { std::tie(psi_m[i], kB_exact[i]) = magnet_linkage(m, setup, res.x[i], sol0.A); },
      threads_req);

  // --- The positions, in fixed blocks.
  const std::size_t bsize = std::max<std::size_t>(1, po.block_positions);
  const std::size_t nblocks = (nx + bsize - 1) / bsize;
  res.blocks = nblocks;
  res.rows.assign(nx * nI, SweepRow{});
  if (options.keep_solutions) {
    res.A.assign(nx * nI, Eigen::VectorXd());
    res.iron_element_B.assign(nx * nI, {});
  }
  // Workers report a failed position instead of throwing (the row is marked, the sweep goes on).
  solver::SolverOptions worker_options = res.solver_options;
  worker_options.newton.error_on_nonconvergence = false;
  WorkerPool pool(p0, m, worker_options);
  common::Progress progress(fmt::format("sweep {} x {}", nx, nI), options.progress ? nx * nI : 0);

  const auto run_block = [&](std::size_t job) {
    const std::size_t k = job / nblocks, b = job % nblocks;
    const double I = res.currents[k];
    Worker* w = pool.acquire();
    struct Release {
      WorkerPool& p;
      Worker* w;
      ~Release() { p.release(w); }
    } release{pool, w};
    solver::MagnetostaticSolver& sv = *w->sv;
    solver::Solution prev = sol0, prev2;
    bool have_prev2 = false;
    for (std::size_t i = b * bsize; i < std::min(nx, (b + 1) * bsize); ++i) {
      const double x = res.x[i];
      auto ts = Clock::now();
      sv.set_sources(setup.problem(x, I));
      solver::Solution guess;
      const solver::Solution* start = &prev;
      if (po.extrapolate && have_prev2) {
        guess.A = 2 * prev.A - prev2.A;
        start = &guess;
      }
      solver::Solution s;
      SweepRow& row = res.rows[k * nx + i];
      const bool forced = std::find(options.fail_rows_for_testing.begin(), options.fail_rows_for_testing.end(),
                                    k * nx + i) != options.fail_rows_for_testing.end();
      if (forced) {
        s.converged = false;
        s.reason = "failure injected for testing (SweepOptions::fail_rows_for_testing)";
      } else {
        try {
          s = sv.solve(start);
        } catch (const common::InputError&) {
          throw;
        } catch (const common::SolverError& e) {
          s.converged = false;
          s.breakdown = true;
          s.reason = e.what();
        }
      }
      if (!s.converged) {
        // A failed position: marked, never used as a warm start; the block goes on from the last
        // good solution.
        row = failed_row(x, I, solve_status(s), s.reason);
        row.newton_iterations = static_cast<int>(s.history.size());
        row.psi_magnet = psi_m[i];  // from the zero-current field, valid
        row.kB_exact = kB_exact[i];
        common::log::warn("{}: {} (row marked, the sweep goes on)", where(x, I), first_line(s.reason));
        progress.tick();
        continue;
      }
      const solver::SolveTimings& st = sv.timings();
      w->t.solve += since(ts);
      w->t.assembly += st.assembly;
      w->t.factorization += st.factorization;
      w->t.triangular += st.solve;
      const double st_assembly = st.assembly, st_factorization = st.factorization;

      RowTimings rt;
      row = evaluate_row(sv, s, sol0.A, setup.coil, setup.sign, analyzer, free_air, po, &rt);
      row.x = x;
      row.psi_magnet = psi_m[i];
      row.kB_exact = kB_exact[i];
      w->t.stress += rt.stress;
      w->t.inductance += rt.inductance;
      w->t.saturation += rt.saturation;
      w->t.assembly += sv.timings().assembly - st_assembly;
      w->t.factorization += sv.timings().factorization - st_factorization;
      if (options.keep_solutions) {
        res.A[k * nx + i] = s.A;
        res.iron_element_B[k * nx + i] = analyzer.iron_element_B(s.A);
      }
      prev2 = std::move(prev);
      have_prev2 = true;
      prev = std::move(s);
      progress.tick();
    }
  };
  common::ItemRunner& runner = common::item_runner();
  if (options.distribute && runner.ranks() > 1) {
    // Issue 18: the blocks over the ranks; every block's rows come back as bytes.
    const auto block_rows = [&](std::size_t job, auto&& visit) {
      const std::size_t k = job / nblocks, b = job % nblocks;
      for (std::size_t i = b * bsize; i < std::min(nx, (b + 1) * bsize); ++i) visit(res.rows[k * nx + i]);
    };
    const std::vector<std::string> bytes = runner.run(
        nblocks * nI,
        [&](std::size_t job) {
          run_block(job);
          common::ByteWriter w;
          block_rows(job, [&](const SweepRow& row) { write_row_bytes(w, row); });
          return w.take();
        },
        options.threads ? options.threads : po.threads, {});
    if (!runner.root()) {
      res.rows.clear();  // rank 0 holds the rows
      return res;
    }
    for (std::size_t job = 0; job < bytes.size(); ++job) {
      common::ByteReader rd(bytes[job]);
      block_rows(job, [&](SweepRow& row) { row = read_row_bytes(rd); });
    }
  } else {
    common::parallel_for(nblocks * nI, run_block, threads_req);
  }
  progress.done();
  res.threads = std::min<unsigned>(threads_req, static_cast<unsigned>(nblocks * nI));

  // --- Derivatives over the sweep: virtual work (T3.5), (T3.6) and k_B (T3.8); K (T3.8).
  const std::vector<double> kB = derivative_3pt(res.x, psi_m);
  for (std::size_t k = 0; k < nI; ++k) {
    std::vector<double> Wc(nx);
    for (std::size_t i = 0; i < nx; ++i) Wc[i] = res.rows[k * nx + i].coenergy;
    const std::vector<double> Fv = derivative_3pt(res.x, Wc);
    for (std::size_t i = 0; i < nx; ++i) {
      SweepRow& row = res.rows[k * nx + i];
      row.F_virtual = Fv[i];
      row.kB = kB[i];
      if (row.I == 0) row.K = row.kB_exact;  // (T3.8): the limit of F/I (evaluate_row gives F/I otherwise)
    }
  }
  {
    std::size_t n_nan = 0;
    const SweepRow* first = nullptr;
    for (const auto& row : res.rows)
      if (row.ok() && std::isnan(row.F_stress)) {
        if (!first) first = &row;
        ++n_nan;
      }
    if (first)
      common::log::warn("stress tensor not available at {} of {} positions (F_stress_N = nan, first at x = {:.6g} mm): "
                        "the coil touches non-air material there (iron, a magnet or the boundary), so no air band "
                        "carries the stress-tensor weight; F_lorentz_N and F_virtual_N are unaffected",
                        n_nan, res.rows.size(), first->x / common::units::mm);
  }
  for (const auto& w : pool.all()) {
    SweepTimings& T = res.timings;
    T.setup += w->t.setup;
    T.solve += w->t.solve;
    T.assembly += w->t.assembly;
    T.factorization += w->t.factorization;
    T.triangular += w->t.triangular;
    T.stress += w->t.stress;
    T.inductance += w->t.inductance;
    T.saturation += w->t.saturation;
  }
  res.timings.wall = since(t_start);
  if (options.error_estimate) res.error_estimate = estimate_sweep_error(c, options, res);
  return res;
}

SweepFrame sweep_frame(const SweepResult& r, std::size_t row) {
  if (row >= r.A.size() || r.A[row].size() == 0)
    throw std::out_of_range("sweep_frame: the sweep kept no solution for this row (SweepOptions::keep_solutions)");
  SweepFrame f;
  f.x = r.rows[row].x;
  f.I = r.rows[row].I;
  f.B_abs_T = recover_nodal_B(*r.mesh, r.A[row]).B_abs;
  f.rA_Wb = flux_function(*r.mesh, r.A[row]);
  f.iron_element_B_T = r.iron_element_B[row];
  return f;
}

}  // namespace vca::postproc
