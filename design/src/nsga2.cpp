#include <vca/design/nsga2.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include <fmt/format.h>

#include <vca/common/parallel.hpp>
#include <vca/design/hypervolume.hpp>
#include <vca/design/nondominated.hpp>
#include <vca/design/rng.hpp>
#include <vca/design/variation.hpp>

namespace vca::design {

namespace {

void check_options(const MooProblem& pb, const Nsga2Options& o) {
  auto bad = [](const std::string& what) { throw std::invalid_argument("NSGA-II: " + what); };
  if (pb.n_var() == 0 || pb.n_obj() < 2) bad("the problem needs >= 1 variable and >= 2 objectives");
  if (o.population < 4) bad(fmt::format("population must be >= 4 (got {})", o.population));
  if (!(o.crossover_fraction >= 0 && o.crossover_fraction <= 1)) bad("crossover_fraction must lie in [0, 1]");
  if (!(o.eta_c >= 0) || !(o.eta_m >= 0)) bad("distribution indices must be >= 0");
  if (o.mutation_probability > 1) bad("mutation_probability must be <= 1");
  if (!(o.function_tolerance >= 0)) bad("function_tolerance must be >= 0");
  if (o.stall_generations == 0) bad("stall_generations must be >= 1");
  if (!(o.constraint_tolerance >= 0)) bad("constraint_tolerance must be >= 0");
  if (!o.hv_reference.empty() && o.hv_reference.size() != pb.n_obj())
    bad(fmt::format("hv_reference has {} values for {} objectives", o.hv_reference.size(), pb.n_obj()));
  const auto lo = pb.lower(), hi = pb.upper();
  if (lo.size() != pb.n_var() || hi.size() != pb.n_var()) bad("bounds do not match n_var");
  for (std::size_t i = 0; i < lo.size(); ++i)
    if (!(lo[i] <= hi[i]) || !std::isfinite(lo[i]) || !std::isfinite(hi[i]))
      bad(fmt::format("bounds of variable {} are not a finite interval", i));
}

// A population with its Pareto ranks and crowding distances.
struct Population {
  std::vector<double> x, f, v;
  std::vector<std::size_t> rank;
  std::vector<double> crowd;
};

class Engine {
 public:
  Engine(const MooProblem& pb, const Nsga2Options& o)
      : pb_(pb), o_(o), n_(pb.n_var()), m_(pb.n_obj()), N_(o.population), lo_(pb.lower()),
        hi_(pb.upper()), rng_(o.seed),
        pm_(o.mutation_probability < 0 ? 1.0 / static_cast<double>(n_) : o.mutation_probability) {}

  Nsga2Result run(const Nsga2Observer& observer) {
    Nsga2Result res;
    res.n_var = n_;
    res.n_obj = m_;
    Population P;
    P.x.resize(N_ * n_);
    for (std::size_t i = 0; i < N_; ++i)
      for (std::size_t j = 0; j < n_; ++j) P.x[i * n_ + j] = rng_.uniform(lo_[j], hi_[j]);
    evaluate(P.x, P.f, P.v);
    res.evaluations = N_;
    rank_population(P);
    record(P, res);

    const std::size_t W = o_.stall_generations;
    for (std::size_t gen = 1; gen <= o_.max_generations; ++gen) {
      Population Q;
      make_offspring(P, Q.x);
      evaluate(Q.x, Q.f, Q.v);
      res.evaluations += N_;
      P = survivors(P, Q);
      res.generations = gen;
      const double hv = record(P, res);
      if (observer && !observer(gen, hv)) {
        res.stop_reason = "stopped by the caller";
        break;
      }
      // (T5.27) mean relative HV change per generation over the last W generations.
      if (!o_.hv_reference.empty() && gen >= W && hv > 0) {
        const double old = res.hv_history[gen - W];
        if (std::abs(hv - old) <= o_.function_tolerance * static_cast<double>(W) * hv) {
          res.converged = true;
          res.stop_reason = fmt::format(
              "converged: hypervolume changed by {:.3g} (relative) over the last {} generations, "
              "below function_tolerance x {} = {:.3g}",
              std::abs(hv - old) / hv, W, W, o_.function_tolerance * static_cast<double>(W));
          break;
        }
      }
    }
    if (res.stop_reason.empty())
      res.stop_reason = fmt::format("max_generations = {} reached", o_.max_generations);

    res.x = std::move(P.x);
    res.f = std::move(P.f);
    res.violation = std::move(P.v);
    res.front = feasible_front(res.f, res.violation, P.rank);
    return res;
  }

 private:
  void evaluate(const std::vector<double>& x, std::vector<double>& f, std::vector<double>& v) const {
    const std::size_t n = x.size() / n_;
    f.assign(n * m_, 0.0);
    v.assign(n, 0.0);
    auto body = [&](std::size_t i) {
      double viol = pb_.evaluate(&x[i * n_], &f[i * m_]);
      if (!(viol >= 0)) viol = std::numeric_limits<double>::infinity();  // NaN or negative
      bool finite = true;
      for (std::size_t k = 0; k < m_; ++k) finite = finite && std::isfinite(f[i * m_ + k]);
      // Objectives of an infeasible point are never compared; make them harmless. A "feasible"
      // point with an undefined objective is treated as infinitely infeasible.
      if (!finite) {
        if (viol <= o_.constraint_tolerance) viol = std::numeric_limits<double>::infinity();
        for (std::size_t k = 0; k < m_; ++k) f[i * m_ + k] = 0.0;
      }
      v[i] = viol;
    };
    common::parallel_for(n, body, o_.threads);
  }

  // Fronts of P -> rank and crowding (crowding only within feasible fronts; infeasible fronts
  // are ordered by violation alone).
  void rank_population(Population& P) const {
    const auto fronts = nondominated_fronts(P.f, m_, P.v, o_.constraint_tolerance);
    P.rank.assign(P.v.size(), 0);
    P.crowd.assign(P.v.size(), 0.0);
    for (std::size_t k = 0; k < fronts.size(); ++k) {
      const bool feasible = P.v[fronts[k].front()] <= o_.constraint_tolerance;
      const auto d = feasible ? crowding_distance(P.f, m_, fronts[k]) : std::vector<double>(fronts[k].size(), 0.0);
      for (std::size_t j = 0; j < fronts[k].size(); ++j) {
        P.rank[fronts[k][j]] = k;
        P.crowd[fronts[k][j]] = d[j];
      }
    }
  }

  // Crowded binary tournament: lower rank wins, then larger crowding distance, then a coin.
  std::size_t tournament(const Population& P) {
    const std::size_t a = rng_.below(N_), b = rng_.below(N_);
    if (P.rank[a] != P.rank[b]) return P.rank[a] < P.rank[b] ? a : b;
    if (P.crowd[a] != P.crowd[b]) return P.crowd[a] > P.crowd[b] ? a : b;
    return rng_.coin() ? a : b;
  }

  void make_offspring(const Population& P, std::vector<double>& qx) {
    qx.assign(N_ * n_, 0.0);
    std::vector<double> c1(n_), c2(n_);
    for (std::size_t k = 0; k < N_; k += 2) {
      const std::size_t a = tournament(P), b = tournament(P);
      const double* pa = &P.x[a * n_];
      const double* pb = &P.x[b * n_];
      if (rng_.uniform() < o_.crossover_fraction) {
        sbx_crossover(pa, pb, c1.data(), c2.data(), lo_.data(), hi_.data(), n_, o_.eta_c, rng_);
      } else {
        std::copy(pa, pa + n_, c1.begin());
        std::copy(pb, pb + n_, c2.begin());
      }
      polynomial_mutation(c1.data(), lo_.data(), hi_.data(), n_, o_.eta_m, pm_, rng_);
      polynomial_mutation(c2.data(), lo_.data(), hi_.data(), n_, o_.eta_m, pm_, rng_);
      std::copy(c1.begin(), c1.end(), qx.begin() + static_cast<std::ptrdiff_t>(k * n_));
      if (k + 1 < N_) std::copy(c2.begin(), c2.end(), qx.begin() + static_cast<std::ptrdiff_t>((k + 1) * n_));
    }
  }

  // Elitist replacement: the best N of P u Q by (front, crowding distance).
  Population survivors(const Population& P, const Population& Q) const {
    Population R;
    R.x = P.x;
    R.x.insert(R.x.end(), Q.x.begin(), Q.x.end());
    R.f = P.f;
    R.f.insert(R.f.end(), Q.f.begin(), Q.f.end());
    R.v = P.v;
    R.v.insert(R.v.end(), Q.v.begin(), Q.v.end());
    const auto fronts = nondominated_fronts(R.f, m_, R.v, o_.constraint_tolerance);

    Population S;
    S.x.reserve(N_ * n_);
    S.f.reserve(N_ * m_);
    auto take = [&](std::size_t i, std::size_t rank, double crowd) {
      S.x.insert(S.x.end(), R.x.begin() + static_cast<std::ptrdiff_t>(i * n_),
                 R.x.begin() + static_cast<std::ptrdiff_t>((i + 1) * n_));
      S.f.insert(S.f.end(), R.f.begin() + static_cast<std::ptrdiff_t>(i * m_),
                 R.f.begin() + static_cast<std::ptrdiff_t>((i + 1) * m_));
      S.v.push_back(R.v[i]);
      S.rank.push_back(rank);
      S.crowd.push_back(crowd);
    };
    for (std::size_t k = 0; k < fronts.size() && S.v.size() < N_; ++k) {
      const auto& fr = fronts[k];
      const bool feasible = R.v[fr.front()] <= o_.constraint_tolerance;
      const auto d = feasible ? crowding_distance(R.f, m_, fr) : std::vector<double>(fr.size(), 0.0);
      std::vector<std::size_t> order(fr.size());
      std::iota(order.begin(), order.end(), std::size_t{0});
      const std::size_t room = N_ - S.v.size();
      if (fr.size() > room)  // last front: the least crowded first, ties by index
        std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return d[a] > d[b]; });
      for (std::size_t j = 0; j < std::min(room, fr.size()); ++j) take(fr[order[j]], k, d[order[j]]);
    }
    return S;
  }

  std::vector<std::size_t> feasible_front(const std::vector<double>& f, const std::vector<double>& v,
                                          const std::vector<std::size_t>& rank) const {
    (void)f;
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < v.size(); ++i)
      if (rank[i] == 0 && v[i] <= o_.constraint_tolerance) out.push_back(i);
    return out;
  }

  double record(const Population& P, Nsga2Result& res) const {
    double hv = 0;
    if (!o_.hv_reference.empty()) {
      std::vector<double> pts;
      for (std::size_t i : feasible_front(P.f, P.v, P.rank))
        pts.insert(pts.end(), P.f.begin() + static_cast<std::ptrdiff_t>(i * m_),
                   P.f.begin() + static_cast<std::ptrdiff_t>((i + 1) * m_));
      hv = m_ <= 3 ? hypervolume(pts, o_.hv_reference) : 0.0;
    }
    res.hv_history.push_back(hv);
    res.evaluations_history.push_back(res.evaluations);
    return hv;
  }

  const MooProblem& pb_;
  const Nsga2Options& o_;
  std::size_t n_, m_, N_;
  std::vector<double> lo_, hi_;
  Rng rng_;
  double pm_;
};

}  // namespace

Nsga2Result run_nsga2(const MooProblem& problem, const Nsga2Options& options,
                      const Nsga2Observer& observer) {
  check_options(problem, options);
  if (!options.hv_reference.empty() && problem.n_obj() > 3)
    throw std::invalid_argument("NSGA-II: hypervolume (and the convergence rule) needs <= 3 objectives");
  Engine engine(problem, options);
  return engine.run(observer);
}

}  // namespace vca::design
