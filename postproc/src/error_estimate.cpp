// estimate_sweep_error: the discretisation error of a sweep from a pair of meshes (T3.17).
#include <vca/postproc/sweep.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include <vca/common/log.hpp>
#include <vca/common/units.hpp>

namespace vca::postproc {

namespace {

// Every mesh size of the model times s: the global and background caps, per-region sizes, the
// refinement boxes. The geometry (arc polygons, max_segment_deg) is kept, so that the pair
// differs in the field discretisation only.
void scale_mesh_sizes(mesh::Model& m, double s) {
  mesh::MeshControls& mc = m.base.mesh;
  mc.size *= s;
  mc.max_size *= s;
  for (auto& [name, v] : mc.region_size) v *= s;
  for (auto& f : mc.refine) f.size *= s;
  for (auto& r : m.base.regions) r.mesh_size *= s;
}

// Indices of n positions spread over the sweep: the first, the last and evenly between.
std::vector<std::size_t> spread(std::size_t nx, std::size_t n) {
  std::vector<std::size_t> out;
  if (nx == 0 || n == 0) return out;
  n = std::min(n, nx);
  for (std::size_t j = 0; j < n; ++j) {
    const std::size_t i = n == 1 ? 0 : static_cast<std::size_t>(std::lround(double(j) * double(nx - 1) / double(n - 1)));
    if (out.empty() || out.back() != i) out.push_back(i);
  }
  return out;
}

}  // namespace

// (T3.17) Pair estimate. Q_h is the sweep's value on its mesh (sizes h), Q_h2 the value on the
// same geometry with every size halved, at the same x and current:
//   eta_Q(x) = |Q_h(x) - Q_h2(x)| / |Q_h2(x)|,    eta_Q = max over the sampled x (and currents).
// If Q_h2 is much closer to the exact Q than Q_h (error falling by 2^p per halving, p > 1),
// eta_Q(x) = |Q_h - Q| / |Q| (1 + O(2^-p)). The effectivity eta / true error is checked on the
// analytic coaxial coils (tests/postproc/test_error_estimate.cpp). The maximum over a few
// positions is an estimate of the maximum over the stroke, not a bound.
SweepErrorEstimate estimate_sweep_error(const mesh::Model& model, const SweepOptions& options, const SweepResult& sweep) {
  const auto t0 = std::chrono::steady_clock::now();
  SweepErrorEstimate est;
  est.mesh_scale = options.error_mesh_scale;
  const std::vector<std::size_t> idx = spread(sweep.x.size(), options.error_positions);
  for (std::size_t i : idx) est.x.push_back(sweep.x[i]);
  est.dofs = sweep.dofs;
  est.method = fmt::format("mesh pair: the sweep's mesh against the same geometry with every mesh size x {}, at {} "
                           "positions spread over the sweep (first and last included) and every current; "
                           "estimate = max |Q - Q_fine| / |Q_fine| over them (docs/theory.md T3.17)",
                           est.mesh_scale, est.x.size());

  mesh::Model fine = model;
  scale_mesh_sizes(fine, est.mesh_scale);
  SweepOptions fo = options;
  fo.x = est.x;
  fo.currents = sweep.currents;
  fo.error_estimate = false;
  fo.progress = false;
  fo.keep_solutions = false;
  fo.fail_rows_for_testing.clear();
  fo.distribute = false;  // rank 0 alone (under MPI the other ranks have returned from run_sweep)
  // One block per position: each starts from the zero-current field, and the positions are
  // parallel work items (with the default 8 the few positions would be one block on one thread).
  fo.post.block_positions = 1;
  const SweepResult fr = run_sweep(fine, fo);
  est.dofs_fine = fr.dofs;

  struct Q {
    const char* name;
    double SweepRow::*member;
  };
  const Q qs[] = {{"F_lorentz", &SweepRow::F_lorentz}, {"psi", &SweepRow::psi},   {"L_inc", &SweepRow::L_inc},
                  {"L_app", &SweepRow::L_app},         {"K", &SweepRow::K},       {"psi_magnet", &SweepRow::psi_magnet}};
  for (const Q& q : qs) {
    QuantityErrorEstimate e;
    e.name = q.name;
    for (std::size_t k = 0; k < sweep.currents.size(); ++k)
      for (std::size_t j = 0; j < idx.size(); ++j) {
        const SweepRow& a = sweep.row(k, idx[j]);
        const SweepRow& b = fr.row(k, j);
        if (!a.ok() || !b.ok()) continue;
        const double ref = b.*q.member, val = a.*q.member;
        if (!(std::abs(ref) > 0) || !std::isfinite(val)) continue;
        const double rel = std::abs(val - ref) / std::abs(ref);
        ++e.samples;
        if (rel >= e.max_rel) {
          e.max_rel = rel;
          e.x = a.x;
          e.I = a.I;
        }
      }
    est.quantities.push_back(e);
  }
  est.fine_rows = fr.rows;
  est.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  common::log::debug("sweep: error estimate on {} + {} unknowns at {} positions, {:.3f} s", est.dofs, est.dofs_fine,
                     est.x.size(), est.wall);
  return est;
}

}  // namespace vca::postproc
