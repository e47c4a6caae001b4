// FEA verification of design candidates (docs/theory.md 5.8, T5.36-T5.38).
#include <vca/design/verify.hpp>

#include <vca/common/error.hpp>
#include <vca/common/log.hpp>
#include <vca/common/item_runner.hpp>
#include <vca/common/units.hpp>
#include <vca/solver/field.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include <fmt/format.h>

namespace vca::design {

namespace {

using common::units::mm;
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// (T5.36) The screening positions: n over [0, s], both ends included.
std::vector<double> screening_positions(double s, std::size_t n) {
  std::vector<double> x(std::max<std::size_t>(n, 2));
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = s * static_cast<double>(i) / static_cast<double>(x.size() - 1);
  return x;
}

/// |B_r| of the zero-current field at mid-gap, mid-pole (the gap flux density B_g of T5.6).
double gap_flux_density(const postproc::SweepResult& r, const mesh::CvcaParams& p) {
  if (!r.mesh || r.A_magnet.size() == 0) return nan;
  const solver::PointLocator loc(*r.mesh);
  const mesh::Point at(p.r + 0.5 * p.g, p.x1 + p.x3 + p.l_m + 0.5 * p.l);
  try {
    return std::abs(solver::flux_density_at(*r.mesh, loc, r.A_magnet, at)[0]);
  } catch (const std::out_of_range&) {
    return nan;
  }
}

// (T5.37) The verdict from the screening sweep.
void judge(const DesignSettings& s, const VerifyOptions& o, const VerifyCandidate& cand,
           const postproc::SweepResult& r, CandidateVerdict& v) {
  const mesh::CvcaParams& p = cand.geometry.cvca;
  const AnalyticPrediction an = analytic_prediction(s, p);
  // The direction the design pushes: the analytic model's sign (a -z magnet with +phi current
  // pushes +z); for a radial magnet, the sign of the mean FEA force.
  double sign = an.force_sign;
  if (sign == 0) {
    double sum = 0;
    for (const auto& row : r.rows)
      if (row.ok()) sum += row.F_lorentz;
    sign = sum < 0 ? -1.0 : 1.0;
  }
  v.F_analytic = an.forward.F;
  v.B_g_analytic = an.B_g;
  v.P_fea = an.forward.P;  // I^2 R of the built coil (its own g - c, l + s, N; rho of [design])
  v.B_g_fea = gap_flux_density(r, p);

  v.F_min = v.K_min = v.L_min = std::numeric_limits<double>::infinity();
  v.F_max = v.K_max = v.L_max = -std::numeric_limits<double>::infinity();
  v.B_avg_max_iron = 0;
  v.B_magnet_min = std::numeric_limits<double>::infinity();
  v.demag_margin = nan;
  v.F_below_from = v.F_below_to = nan;
  double F_sum = 0, K_sum = 0;
  std::size_t n_ok = 0;
  bool demag_ok = true, saturated = false, reversed = false;
  std::vector<std::string> failed_at;
  for (const auto& row : r.rows) {
    v.newton_iterations += row.newton_iterations;
    if (!row.ok()) {
      failed_at.push_back(fmt::format("x = {:.3g} mm: {}", row.x / mm, row.reason.substr(0, row.reason.find('\n'))));
      continue;
    }
    ++n_ok;
    const double F = sign * row.F_lorentz;
    const double K = row.I != 0 ? F / row.I : sign * row.K;
    if (F < v.F_min) v.F_min = F, v.x_F_min = row.x;
    v.F_max = std::max(v.F_max, F);
    v.K_min = std::min(v.K_min, K);
    v.K_max = std::max(v.K_max, K);
    F_sum += F;
    K_sum += K;
    if (F < o.F_required * (1 - 1e-9)) {
      if (std::isnan(v.F_below_from)) v.F_below_from = row.x;
      v.F_below_to = row.x;
    }
    reversed = reversed || F <= 0;
    v.F_reluctance_max = std::max(v.F_reluctance_max, std::abs(row.F_lorentz - row.I * row.kB_exact));
    v.L_min = std::min(v.L_min, row.L_inc);
    v.L_max = std::max(v.L_max, row.L_inc);
    if (std::isfinite(row.sat.B_avg_max_iron_T)) v.B_avg_max_iron = std::max(v.B_avg_max_iron, row.sat.B_avg_max_iron_T);
    if (!row.sat.iron.empty() && (v.sat_region.empty() || row.sat.sat_region_fraction > v.sat_fraction_max)) {
      v.sat_fraction_max = row.sat.sat_region_fraction;
      v.sat_region = row.sat.sat_region;
      v.sat_x = row.x;
    }
    saturated = saturated || row.sat.saturated;
    for (const auto& m : row.sat.magnets) {
      v.B_magnet_min = std::min(v.B_magnet_min, m.Bd_avg_min_T);
      if (m.has_knee) {
        const double margin = 1 - m.Hd_at_min_A_per_m / m.H_knee_A_per_m;
        if (std::isnan(v.demag_margin) || margin < v.demag_margin) v.demag_margin = margin;
      }
      demag_ok = demag_ok && m.demag_ok;
    }
  }
  if (n_ok == 0) {
    v.status = "failed";
    v.failure = failed_at.empty() ? "no position solved" : failed_at.front();
    for (double* d : {&v.F_min, &v.F_max, &v.K_min, &v.K_max, &v.L_min, &v.L_max, &v.B_magnet_min}) *d = nan;
  } else {
    const double F_mean = F_sum / static_cast<double>(n_ok), K_mean = K_sum / static_cast<double>(n_ok);
    v.K_ripple_pct = K_mean != 0 ? 100 * (v.K_max - v.K_min) / std::abs(K_mean) : nan;
    v.F_fea_over_analytic = v.F_analytic > 0 ? F_mean / v.F_analytic : nan;
    if (!std::isfinite(v.B_magnet_min)) v.B_magnet_min = nan;
    if (!failed_at.empty()) {
      v.status = "positions_failed";
      v.failure = fmt::format("{} of {} positions failed; first: {}", failed_at.size(), r.rows.size(), failed_at.front());
    }
  }

  auto reason = [&](const char* code, std::string detail) {
    v.reasons.emplace_back(code);
    v.details.push_back(std::move(detail));
  };
  if (n_ok > 0 && v.F_min < o.F_required * (1 - 1e-9))
    reason("force_below_requirement",
           fmt::format("F = {:.2f} N < {:.4g} N required on x = {:.3g}..{:.3g} mm (minimum at x = {:.3g} mm)", v.F_min,
                       o.F_required, v.F_below_from / mm, v.F_below_to / mm, v.x_F_min / mm));
  if (n_ok > 0 && reversed)
    reason("force_reversal", fmt::format("the force reverses: {:.2f} N at x = {:.3g} mm (reluctance force up to "
                                         "{:.2f} N)", v.F_min, v.x_F_min / mm, v.F_reluctance_max));
  if (saturated)
    reason("saturated", fmt::format("{}: {:.0f} % of its volume above the knee at x = {:.3g} mm (threshold {:.0f} %)",
                                    v.sat_region, 100 * v.sat_fraction_max, v.sat_x / mm, 100 * o.post.sat_threshold));
  if (!demag_ok)
    reason("demagnetised", fmt::format("the magnet's operating point passes its knee (margin {:.2f}, B.d down to "
                                       "{:.3f} T)", v.demag_margin, v.B_magnet_min));
  if (v.P_fea > o.P_max * (1 + 1e-9))
    reason("power_above_limit", fmt::format("P = {:.1f} W > {:.4g} W at I = {:.3f} A", v.P_fea, o.P_max, v.I));
  if (v.status != "ok") reason("solver_failed", v.failure);
  v.pass = v.reasons.empty();
}

}  // namespace

std::vector<VerifyCandidate> case_candidates(const DesignSettings& s, const mesh::CvcaParams& case_cvca) {
  VerifyCandidate c;
  c.index = 0;
  c.label = "case";
  c.geometry = case_candidate(s, case_cvca);
  return {c};
}

std::vector<VerifyCandidate> pareto_candidates(const DesignSettings& s, const std::vector<ParetoCsvRow>& rows,
                                               const std::string& rows_spec) {
  const std::vector<std::size_t> pick = select_rows(rows_spec, rows);
  const CandidateTemplate t = candidate_template(s);
  std::vector<VerifyCandidate> out;
  for (std::size_t i : pick) {
    VerifyCandidate c;
    c.index = i;
    c.label = fmt::format("row {}", i);
    c.selected = rows[i].selected;
    c.pareto = rows[i];
    c.geometry = candidate_geometry(s, t, rows[i].geometry());
    out.push_back(std::move(c));
  }
  return out;
}

// (T5.36) One screening sweep per candidate, candidates in parallel (threads, or MPI ranks
// through common::item_runner()): every candidate's verdict travels as bytes (verdict_bytes) and
// lands in its own slot, and each sweep runs on one thread with fixed blocks, so the results do
// not depend on the thread count, the rank count or the order the items finished in.
std::vector<CandidateVerdict> verify_candidates(const DesignSettings& s, const std::vector<VerifyCandidate>& candidates,
                                                const VerifyOptions& o, const std::function<void(std::size_t)>& on_done) {
  common::ItemRunner& runner = common::item_runner();
  if (o.keep_sweeps && runner.ranks() > 1)
    throw common::InputError("", "--keep", 0, "the candidates' sweeps stay on the ranks that ran them: --keep needs a "
                                             "run without mpirun");
  std::vector<std::optional<postproc::SweepResult>> kept(o.keep_sweeps ? candidates.size() : 0);
  const auto verify_one = [&](std::size_t k) {
    const auto t0 = std::chrono::steady_clock::now();
    CandidateVerdict v;
    const VerifyCandidate& cand = candidates[k];
    try {
      mesh::CvcaParams p = cand.geometry.cvca;
      if (std::find(o.break_candidates_for_testing.begin(), o.break_candidates_for_testing.end(), k) !=
          o.break_candidates_for_testing.end())
        p.g = 0.5 * p.c;  // the coil cannot fit: validate() refuses it (test hook)
      std::map<std::string, mesh::MaterialSpec> materials = o.materials;
      for (const auto& [name, m] : cand.materials) materials[name] = m;
      const mesh::Model model = mesh::cvca_model(p, materials, o.mesh_controls, o.boundary, cand.label, o.source);
      postproc::SweepOptions so;
      so.x = screening_positions(p.s, o.positions);
      so.currents = o.currents.empty() ? std::vector<double>{p.current()} : o.currents;
      so.threads = 1;
      so.progress = false;
      so.solver = o.solver;
      so.post = o.post;
      so.post.threads = 1;
      so.post.apparent_inductance = false;  // L_app is not part of the verdict (L_inc is reported)
      postproc::SweepResult r = postproc::run_sweep(model, so);
      v.I = so.currents.front();
      judge(s, o, cand, r, v);
      if (o.keep_sweeps) kept[k] = std::move(r);  // in this process: keep_sweeps needs one rank
    } catch (const std::exception& e) {
      // A candidate that cannot be meshed or solved is marked; the others go on.
      v = CandidateVerdict{};
      v.status = "failed";
      v.failure = std::string(e.what()).substr(0, std::string(e.what()).find('\n'));
      v.reasons = {"solver_failed"};
      v.details = {v.failure};
      v.pass = false;
      for (double* d : {&v.F_min, &v.F_max, &v.x_F_min, &v.K_min, &v.K_max, &v.K_ripple_pct, &v.F_reluctance_max,
                        &v.sat_fraction_max, &v.sat_x, &v.B_avg_max_iron, &v.B_magnet_min, &v.demag_margin,
                        &v.F_fea_over_analytic, &v.B_g_fea, &v.L_min, &v.L_max, &v.F_below_from, &v.F_below_to})
        *d = nan;
      const AnalyticPrediction an = analytic_prediction(s, cand.geometry.cvca);
      v.F_analytic = an.forward.F;
      v.B_g_analytic = an.B_g;
      v.P_fea = an.forward.P;
      common::log::warn("verify {}: {}", cand.label, v.failure);
    }
    v.wall_s = since(t0);
    return verdict_bytes(v);
  };
  const std::vector<std::string> bytes = runner.run(candidates.size(), verify_one, o.threads, on_done);
  std::vector<CandidateVerdict> out;
  out.reserve(bytes.size());
  for (std::size_t k = 0; k < bytes.size(); ++k) {
    out.push_back(verdict_from_bytes(bytes[k]));
    if (o.keep_sweeps) out.back().sweep = std::move(kept[k]);
  }
  return out;
}

// (T5.38) The knee of the passing set by the case's selection rule (select_index, T5.31).
std::optional<std::size_t> recommend(const DesignSettings& s, const std::vector<VerifyCandidate>& candidates,
                                     const std::vector<CandidateVerdict>& verdicts) {
  std::vector<std::size_t> passing;
  std::vector<double> f;
  for (std::size_t k = 0; k < candidates.size(); ++k)
    if (verdicts[k].pass) {
      const auto& p = candidates[k].geometry.cvca;
      passing.push_back(k);
      f.insert(f.end(), {p.r, p.g, p.r_m});
    }
  if (passing.empty()) return std::nullopt;
  return passing[select_index(s, f)];
}

std::optional<std::size_t> closest_to_passing(const std::vector<CandidateVerdict>& verdicts) {
  std::optional<std::size_t> best;
  for (std::size_t k = 0; k < verdicts.size(); ++k) {
    const auto& v = verdicts[k];
    if (v.status == "failed") continue;
    if (!best || v.reasons.size() < verdicts[*best].reasons.size() ||
        (v.reasons.size() == verdicts[*best].reasons.size() && v.F_min > verdicts[*best].F_min))
      best = k;
  }
  return best;
}

}  // namespace vca::design
