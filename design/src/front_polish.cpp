#include <vca/design/front_polish.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include <nlopt.hpp>

#include <vca/common/parallel.hpp>
#include <vca/design/nondominated.hpp>

namespace vca::design {

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
// Continuation (T5.39 step 2): steps of this many target spacings, at most this many per end.
constexpr double extension_steps = 5.0;
constexpr std::size_t max_extension = 2000;

// One scalarised solve: the problem, the reference point z, the scales s, which objectives are
// bounded by t (all for (T5.39) step 2, one for an extreme), and the best feasible point seen.
struct Scalarised {
  const MooProblem* problem = nullptr;
  std::vector<double> z, s;
  std::vector<char> active;
  double rho = 1e-4, tol = 1e-6;
  std::size_t n = 0, m = 0, nc = 1, evaluations = 0;
  // the last evaluated x (COBYLA asks for the objective and the constraints at the same x)
  std::vector<double> last_x, last_f, last_g;
  double last_v = inf;
  // the best feasible point visited, by the scalarising value
  std::vector<double> best_x, best_f;
  double best_value = inf;

  void evaluate(const double* y) {
    if (!last_x.empty() && std::equal(last_x.begin(), last_x.end(), y)) return;
    last_x.assign(y, y + n);
    last_f.assign(m, 0.0);
    last_g.assign(nc, 0.0);
    last_v = problem->evaluate_constraints(y, last_f.data(), last_g.data());
    ++evaluations;
    for (double fk : last_f)
      if (!std::isfinite(fk)) last_v = inf;
    if (last_v <= tol) {
      const double val = value(last_f);
      if (val < best_value) {
        best_value = val;
        best_x = last_x;
        best_f = last_f;
      }
    }
  }
  double normalised(const std::vector<double>& f, std::size_t k) const { return (f[k] - z[k]) / s[k]; }
  double value(const std::vector<double>& f) const {
    double mx = -inf, sum = 0;
    for (std::size_t k = 0; k < m; ++k) {
      sum += normalised(f, k);
      if (active[k]) mx = std::max(mx, normalised(f, k));
    }
    return mx + rho * sum;
  }
};

// Objective of the (x, t) problem: t + rho sum_k (f_k - z_k)/s_k.
double objective(unsigned dim, const double* y, double*, void* data) {
  auto* c = static_cast<Scalarised*>(data);
  c->evaluate(y);
  double sum = 0;
  for (std::size_t k = 0; k < c->m; ++k) sum += std::isfinite(c->last_f[k]) ? c->normalised(c->last_f, k) : 1e6;
  return y[dim - 1] + c->rho * sum;
}

// Constraints: (f_k - z_k)/s_k - t <= 0 for the active k, the problem's g_j <= 0.
void constraints(unsigned count, double* out, unsigned dim, const double* y, double*, void* data) {
  auto* c = static_cast<Scalarised*>(data);
  c->evaluate(y);
  for (std::size_t k = 0; k < c->m; ++k)
    out[k] = !c->active[k] ? -1.0 : std::isfinite(c->last_f[k]) ? c->normalised(c->last_f, k) - y[dim - 1] : 1e6;
  for (std::size_t j = 0; j < c->nc; ++j)
    out[c->m + j] = std::isfinite(c->last_g[j]) && std::isfinite(c->last_v) ? c->last_g[j] : 1e6;
  (void)count;
}

struct Point {
  std::vector<double> x, f;
};

struct SolveOutcome {
  std::optional<Point> point;
  std::size_t evaluations = 0;
};

SolveOutcome solve(const MooProblem& p, const std::vector<double>& x0, const std::vector<double>& z,
                   const std::vector<double>& s, const std::vector<char>& active, const FrontPolishOptions& o) {
  const std::size_t n = p.n_var(), m = p.n_obj();
  Scalarised c;
  c.problem = &p;
  c.z = z;
  c.s = s;
  c.active = active;
  c.rho = o.rho;
  c.tol = o.constraint_tolerance;
  c.n = n;
  c.m = m;
  c.nc = p.n_constraints();
  std::vector<double> lo = p.lower(), hi = p.upper();
  std::vector<double> y(x0);
  for (std::size_t i = 0; i < n; ++i) y[i] = std::clamp(y[i], lo[i], hi[i]);
  c.evaluate(y.data());
  double t0 = -inf;
  for (std::size_t k = 0; k < m; ++k)
    if (active[k]) t0 = std::max(t0, std::isfinite(c.last_f[k]) ? c.normalised(c.last_f, k) : 1.0);
  y.push_back(t0);
  // t is free; its box only keeps COBYLA's simplex sane (objectives are normalised by the range).
  lo.push_back(t0 - 10.0);
  hi.push_back(t0 + 10.0);
  std::vector<double> step(n + 1);
  for (std::size_t i = 0; i < n; ++i) step[i] = std::max(1e-3 * (hi[i] - lo[i]), 1e-12);
  step[n] = 1e-3;

  nlopt::opt opt(nlopt::LN_COBYLA, static_cast<unsigned>(n + 1));
  opt.set_lower_bounds(lo);
  opt.set_upper_bounds(hi);
  opt.set_min_objective(objective, &c);
  opt.add_inequality_mconstraint(constraints, &c, std::vector<double>(m + c.nc, 0.0));
  opt.set_maxeval(static_cast<int>(o.evaluations_per_solve));
  opt.set_xtol_rel(1e-12);
  opt.set_initial_step(step);
  double val = 0;
  try {
    opt.optimize(y, val);
  } catch (const std::exception&) {
    // roundoff_limited and the like: the best feasible point visited is still valid
  }
  SolveOutcome out;
  out.evaluations = c.evaluations;
  if (!c.best_x.empty()) out.point = Point{c.best_x, c.best_f};
  return out;
}

// Feasible non-dominated subset of pts, exact duplicates dropped, sorted by objective `key`
// (then the others).
std::vector<Point> nondominated_sorted(std::vector<Point> pts, std::size_t m, std::size_t key) {
  std::vector<double> f;
  std::vector<std::size_t> idx;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    f.insert(f.end(), pts[i].f.begin(), pts[i].f.end());
    idx.push_back(i);
  }
  std::vector<Point> out;
  for (std::size_t i : nondominated_subset(f, m, idx)) out.push_back(std::move(pts[i]));
  std::sort(out.begin(), out.end(), [&](const Point& a, const Point& b) {
    if (a.f[key] != b.f[key]) return a.f[key] < b.f[key];
    return a.f < b.f;
  });
  out.erase(std::unique(out.begin(), out.end(), [](const Point& a, const Point& b) { return a.f == b.f; }),
            out.end());
  return out;
}

double distance(const Point& a, const Point& b, const std::vector<double>& s) {
  double d2 = 0;
  for (std::size_t k = 0; k < s.size(); ++k) d2 += std::pow((a.f[k] - b.f[k]) / s[k], 2);
  return std::sqrt(d2);
}

}  // namespace

FrontPolishResult polish_front(const MooProblem& p, const Nsga2Result& nsga, const std::vector<std::size_t>& front,
                               const FrontPolishOptions& o) {
  if (front.empty()) throw std::invalid_argument("polish_front: the front is empty");
  const std::size_t n = p.n_var(), m = p.n_obj();
  FrontPolishResult res;
  res.n_var = n;
  res.n_obj = m;
  const std::size_t target = o.points ? o.points : front.size();

  std::vector<Point> members;
  for (std::size_t i : front)
    members.push_back({std::vector<double>(nsga.x.begin() + static_cast<std::ptrdiff_t>(i * n),
                                           nsga.x.begin() + static_cast<std::ptrdiff_t>((i + 1) * n)),
                       std::vector<double>(nsga.f.begin() + static_cast<std::ptrdiff_t>(i * m),
                                           nsga.f.begin() + static_cast<std::ptrdiff_t>((i + 1) * m))});
  std::vector<double> s(m, 0.0);
  const std::size_t key = 0;  // the ordering objective (all have normalised range 1)
  for (std::size_t k = 0; k < m; ++k) {
    double lo = inf, hi = -inf;
    for (const auto& q : members) lo = std::min(lo, q.f[k]), hi = std::max(hi, q.f[k]);
    s[k] = hi > lo ? hi - lo : std::max(std::abs(hi), 1e-12);
  }

  // Run a batch of solves (independent, one slot each: deterministic for any thread count).
  struct Job {
    std::vector<double> x0, z;
    std::vector<char> active;
  };
  auto run = [&](const std::vector<Job>& jobs) {
    std::vector<SolveOutcome> out(jobs.size());
    common::parallel_for(
        jobs.size(), [&](std::size_t j) { out[j] = solve(p, jobs[j].x0, jobs[j].z, s, jobs[j].active, o); },
        o.threads);
    for (const auto& r : out) {
      ++res.solves;
      res.evaluations += r.evaluations;
      if (!r.point) ++res.failed;
    }
    return out;
  };

  // Step 1: every member.
  std::vector<Job> jobs;
  for (const auto& q : members) jobs.push_back({q.x, q.f, std::vector<char>(m, 1)});
  const auto first = run(jobs);
  std::vector<Point> pts = members;
  for (std::size_t j = 0; j < first.size(); ++j) {
    if (!first[j].point) continue;
    if (first[j].point->f != members[j].f) ++res.improved;
    pts.push_back(*first[j].point);
  }
  pts = nondominated_sorted(std::move(pts), m, key);

  // Step 2: extend both ends by continuation. From the end point b and the nearest point a at
  // least one step back, extrapolate f and x by one step along (b - a) and solve with the
  // extrapolated f as reference point; a solve that fails, is dominated or advances by less than
  // a quarter step is retried from b itself with the step halved twice; then the end is reached
  // (a bound or the region of interest).
  double length = 0;
  for (std::size_t i = 1; i < pts.size(); ++i) length += distance(pts[i - 1], pts[i], s);
  const double h = target > 1 ? length / static_cast<double>(target - 1) : length;
  const double step = extension_steps * h;
  for (int end = 0; end < 2 && step > 0 && pts.size() >= 2; ++end) {
    std::vector<Point> line = pts;  // ordered from the end being extended towards the other
    if (end == 1) std::reverse(line.begin(), line.end());
    std::vector<Point> added;
    for (std::size_t it = 0; it < max_extension; ++it) {
      const Point& b = added.empty() ? line.front() : added.back();
      // a: the nearest point at least one step behind b
      const Point* a = nullptr;
      for (auto q = added.rbegin(); q != added.rend() && !a; ++q)
        if (distance(*q, b, s) >= step) a = &*q;
      for (std::size_t i = 0; i < line.size() && !a; ++i)
        if (distance(line[i], b, s) >= step) a = &line[i];
      if (!a) break;
      // Attempts: extrapolated start, then the end point itself with the step halved twice.
      const double dab = distance(*a, b, s);
      std::optional<Point> c;
      for (int attempt = 0; attempt < 4 && !c; ++attempt) {
        const double st = step / (attempt <= 1 ? 1.0 : attempt == 2 ? 2.0 : 4.0);
        const double w = st / dab, wx = attempt == 0 ? w : 0.0;
        Job jb{std::vector<double>(n), std::vector<double>(m), std::vector<char>(m, 1)};
        for (std::size_t v = 0; v < n; ++v) jb.x0[v] = b.x[v] + wx * (b.x[v] - a->x[v]);
        for (std::size_t k = 0; k < m; ++k) jb.z[k] = b.f[k] + w * (b.f[k] - a->f[k]);
        const auto r = run({jb});
        if (r[0].point && distance(*r[0].point, b, s) >= 0.25 * st && !dominates(b.f.data(), r[0].point->f.data(), m))
          c = r[0].point;
      }
      if (!c) break;
      added.push_back(*c);
    }
    res.extended += added.size();
    pts.insert(pts.end(), added.begin(), added.end());
    pts = nondominated_sorted(std::move(pts), m, key);
  }

  // Step 3: fill the gaps, at the spacing of the extended front.
  length = 0;
  for (std::size_t i = 1; i < pts.size(); ++i) length += distance(pts[i - 1], pts[i], s);
  const double h3 = target > 1 ? length / static_cast<double>(target - 1) : length;
  jobs.clear();
  for (std::size_t i = 1; i < pts.size() && h3 > 0; ++i) {
    const double d = distance(pts[i - 1], pts[i], s);
    if (d <= 1.5 * h3) continue;
    const auto extra = static_cast<std::size_t>(std::ceil(d / h3)) - 1;
    for (std::size_t e = 1; e <= extra; ++e) {
      const double a = static_cast<double>(e) / static_cast<double>(extra + 1);
      Job jb{std::vector<double>(n), std::vector<double>(m), std::vector<char>(m, 1)};
      for (std::size_t v = 0; v < n; ++v) jb.x0[v] = (1 - a) * pts[i - 1].x[v] + a * pts[i].x[v];
      for (std::size_t k = 0; k < m; ++k) jb.z[k] = (1 - a) * pts[i - 1].f[k] + a * pts[i].f[k];
      jobs.push_back(std::move(jb));
    }
  }
  const std::size_t before = pts.size();
  for (const auto& r : run(jobs))
    if (r.point) pts.push_back(*r.point);
  pts = nondominated_sorted(std::move(pts), m, key);
  res.inserted = pts.size() > before ? pts.size() - before : 0;

  // Thin to the target: drop the interior point with the smallest neighbour distance sum
  // (ties: the lower index), the ends stay.
  while (pts.size() > std::max<std::size_t>(target, 2)) {
    std::size_t drop = 1;
    double best = inf;
    for (std::size_t i = 1; i + 1 < pts.size(); ++i) {
      const double c = distance(pts[i - 1], pts[i], s) + distance(pts[i], pts[i + 1], s);
      if (c < best) best = c, drop = i;
    }
    pts.erase(pts.begin() + static_cast<std::ptrdiff_t>(drop));
  }

  for (const auto& q : pts) {
    res.x.insert(res.x.end(), q.x.begin(), q.x.end());
    res.f.insert(res.f.end(), q.f.begin(), q.f.end());
  }
  return res;
}

}  // namespace vca::design
