// Stator sizing by FEA with NLopt COBYLA (docs/theory.md 5.9, T5.40).
#include <vca/design/stator_sizing.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <tuple>

#include <fmt/format.h>
#include <nlopt.hpp>

#include <vca/common/constants.hpp>
#include <vca/common/error.hpp>
#include <vca/common/log.hpp>
#include <vca/common/units.hpp>

namespace vca::design {

namespace {

using common::constants::pi;
constexpr double mm = common::units::mm;

// (T5.40) Volumes of the four iron regions of build_cvca: plate {0..R_A} x {0..x1}, yoke
// {0..r} x {x1..x1+x3}, pole {0..r} x {x1+x3+l_m..L_A}, shell {r+g..R_A} x {x1..L_A}.
double plate_yoke_pole_shell(const mesh::CvcaParams& p) {
  const double RA = p.R_A(), ri = p.r + p.g;
  return pi * RA * RA * p.x1 + pi * p.r * p.r * (p.x3 + p.l) + pi * (RA * RA - ri * ri) * (p.L_A() - p.x1);
}

struct Loop {
  const DesignSettings* s = nullptr;
  const StatorSizingOptions* o = nullptr;
  const VerifyCandidate* start = nullptr;
  double V0 = 1, F_floor = 0, F_scale = 1, t = 0.1;
  std::map<std::tuple<long long, long long, long long>, CandidateVerdict> cache;
  std::vector<StatorEvaluation> history;
  std::size_t fea = 0;
  std::optional<std::size_t> best;  // index into history
  std::vector<CandidateVerdict> best_verdict;  // 0 or 1 element
  // The last point asked for (NLopt calls the objective and the constraints at the same x).
  std::vector<double> last_x;
  StatorEvaluation last;

  long long snap(double v) const { return std::llround(v / o->grid); }
  double value(long long n) const { return static_cast<double>(n) * o->grid; }

  // One FEA sweep per grid point; the constraints are derived from its verdict (F_floor known).
  const CandidateVerdict& verdict(const std::tuple<long long, long long, long long>& key, VerifyCandidate& c) {
    c = with_stator(*start, value(std::get<0>(key)), value(std::get<1>(key)), value(std::get<2>(key)));
    auto it = cache.find(key);
    if (it == cache.end()) {
      it = cache.emplace(key, verify_candidates(*s, {c}, o->screening).front()).first;
      ++fea;
    }
    return it->second;
  }

  StatorEvaluation judge(const VerifyCandidate& c, const CandidateVerdict& v) const {
    StatorEvaluation e;
    e.x1 = c.geometry.cvca.x1;
    e.x2 = c.geometry.cvca.x2;
    e.x3 = c.geometry.cvca.x3;
    e.V_iron = iron_volume(c.geometry.cvca);
    e.status = v.status;
    e.wall_s = v.wall_s;
    if (v.status == "failed" || !std::isfinite(v.F_min)) {
      e.sat_fraction = e.F_min = std::numeric_limits<double>::quiet_NaN();
      e.c_sat = e.c_F = 1.0;  // infeasible by a unit: COBYLA steps back
    } else {
      e.sat_fraction = v.sat_fraction_max;
      e.sat_region = v.sat_region;
      e.F_min = v.F_min;
      e.c_sat = (e.sat_fraction - (t - o->saturation_margin)) / t;
      e.c_F = (F_floor - e.F_min) / F_scale;
    }
    e.sat_margin = t - e.sat_fraction;
    e.feasible = e.status == "ok" && e.c_sat <= 0 && e.c_F <= 0 &&
                 !(o->R_A_max > 0 && c.geometry.cvca.R_A() > o->R_A_max * (1 + 1e-12));
    return e;
  }

  std::tuple<long long, long long, long long> key_of(const double* x_mm) const {
    return std::make_tuple(snap(x_mm[0] * mm), snap(x_mm[1] * mm), snap(x_mm[2] * mm));
  }

  const StatorEvaluation& evaluate(const double* x_mm) {
    const std::vector<double> x(x_mm, x_mm + 3);
    if (x == last_x) return last;
    VerifyCandidate c;
    const CandidateVerdict& v = verdict(key_of(x_mm), c);
    StatorEvaluation e = judge(c, v);
    e.evaluation = history.size() + 1;
    history.push_back(e);
    if (e.feasible && (!best || e.V_iron < history[*best].V_iron)) {
      best = history.size() - 1;
      best_verdict = {v};
    }
    last_x = x;
    last = e;
    return last;
  }
};

double objective(unsigned, const double* x, double*, void* data) {
  auto* L = static_cast<Loop*>(data);
  return L->evaluate(x).V_iron / L->V0;
}

void constraints(unsigned m, double* result, unsigned, const double* x, double*, void* data) {
  auto* L = static_cast<Loop*>(data);
  const StatorEvaluation& e = L->evaluate(x);
  result[0] = e.c_sat;
  result[1] = e.c_F;
  if (m > 2) {  // R_A = r + g + x2 <= R_A_max, in mm
    const auto& p = L->start->geometry.cvca;
    result[2] = (p.r + p.g + x[1] * mm - L->o->R_A_max) / mm;
  }
}

}  // namespace

double iron_volume(const mesh::CvcaParams& p) { return plate_yoke_pole_shell(p); }

VerifyCandidate with_stator(const VerifyCandidate& c, double x1, double x2, double x3) {
  VerifyCandidate out = c;
  mesh::CvcaParams& p = out.geometry.cvca;
  p.x1 = x1;
  p.x2 = x2;
  p.x3 = x3;
  out.geometry.stator.x1 = x1;
  out.geometry.stator.x2 = x2;
  out.geometry.stator.x3 = x3;
  out.geometry.stator.R_A = p.R_A();
  out.geometry.stator.L_A = p.L_A();
  out.geometry.warnings = {fmt::format("stator sized by FEA (T5.40): x1, x2, x3 = {:.3f}, {:.3f}, {:.3f} mm",
                                       x1 / mm, x2 / mm, x3 / mm)};
  return out;
}

StatorSizingResult size_stator_by_fea(const DesignSettings& s, const VerifyCandidate& start,
                                      const StatorSizingOptions& o) {
  const std::string file = o.screening.source;
  if (o.max_evaluations < 1 || o.max_evaluations > 500)
    throw common::InputError(file, "refine.stator_evaluations", 0,
                             fmt::format("{} FEA evaluations: give 1..500 (each is a screening sweep)", o.max_evaluations));
  if (!(o.grid > 0) || !(o.min_thickness > 0) || !(o.max_thickness > o.min_thickness) || !(o.initial_step > 0) ||
      !(o.xtol > 0) || !(o.force_slack >= 0 && o.force_slack < 1) || !(o.saturation_margin >= 0) || !(o.saturation_margin < o.screening.post.sat_threshold) ||
      !(o.R_A_max >= 0))
    throw common::InputError(file, "refine", 0,
                             "stator sizing needs grid, min_thickness < max_thickness, initial_step, xtol > 0, R_A_max >= 0, "
                             "0 <= force_slack < 1 and 0 <= saturation_margin < sat_threshold");
  const mesh::CvcaParams& p0 = start.geometry.cvca;
  Loop L;
  L.s = &s;
  L.o = &o;
  L.start = &start;
  L.t = o.screening.post.sat_threshold;
  L.V0 = iron_volume(p0);

  StatorSizingResult res;
  res.start = start;
  res.V_start = L.V0;
  // The start (on the grid) by itself fixes F_floor.
  const double x0_mm[3] = {p0.x1 / mm, p0.x2 / mm, p0.x3 / mm};
  VerifyCandidate snapped;
  res.start_verdict = L.verdict(L.key_of(x0_mm), snapped);
  const double F0 = res.start_verdict.F_min;
  res.F_floor = std::isfinite(F0) && F0 < o.screening.F_required ? F0 - o.force_slack * std::abs(F0)
                                                                  : o.screening.F_required;
  L.F_floor = res.F_floor;
  L.F_scale = o.screening.F_required > 0 ? o.screening.F_required : 1.0;

  const double lo_x3 = std::max(o.min_thickness, p0.s - p0.l_m);
  std::vector<double> lo = {o.min_thickness / mm, o.min_thickness / mm, lo_x3 / mm};
  std::vector<double> hi(3, o.max_thickness / mm);
  if (o.R_A_max > 0) hi[1] = std::max(lo[1], std::min(hi[1], (o.R_A_max - p0.r - p0.g) / mm));
  std::vector<double> x = {p0.x1 / mm, p0.x2 / mm, p0.x3 / mm};
  for (int i = 0; i < 3; ++i) x[static_cast<std::size_t>(i)] = std::clamp(x[static_cast<std::size_t>(i)], lo[static_cast<std::size_t>(i)], hi[static_cast<std::size_t>(i)]);

  nlopt::opt opt(nlopt::LN_COBYLA, 3);
  opt.set_lower_bounds(lo);
  opt.set_upper_bounds(hi);
  opt.set_min_objective(objective, &L);
  const unsigned m = o.R_A_max > 0 ? 3 : 2;
  opt.add_inequality_mconstraint(constraints, &L, std::vector<double>(m, 0.0));
  opt.set_maxeval(static_cast<int>(o.max_evaluations));
  opt.set_xtol_abs(o.xtol / mm);
  opt.set_initial_step(o.initial_step / mm);
  double val = 0;
  try {
    const nlopt::result r = opt.optimize(x, val);
    switch (r) {
      case nlopt::MAXEVAL_REACHED: res.stop_reason = "max_evaluations"; break;
      case nlopt::XTOL_REACHED: res.stop_reason = "xtol"; break;
      case nlopt::FTOL_REACHED: res.stop_reason = "ftol"; break;
      default: res.stop_reason = fmt::format("nlopt result {}", static_cast<int>(r));
    }
  } catch (const std::exception& e) {
    // roundoff_limited and the like: the best feasible point visited is still valid.
    res.stop_reason = fmt::format("nlopt: {}", e.what());
  }
  res.iterations = L.history.size();
  res.fea_evaluations = L.fea;
  res.history = L.history;
  res.feasible = L.best.has_value();
  if (res.feasible) {
    const StatorEvaluation& b = L.history[*L.best];
    res.best = with_stator(start, b.x1, b.x2, b.x3);
    res.best_verdict = L.best_verdict.front();
    res.V_best = b.V_iron;
  } else {
    res.best = start;
    res.best_verdict = res.start_verdict;
    res.V_best = res.V_start;
    common::log::warn("stator sizing of {}: no feasible stator in {} evaluations", start.label, res.iterations);
  }
  return res;
}

}  // namespace vca::design
