#include <vca/postproc/saturation.hpp>

#include <vca/common/constants.hpp>
#include <vca/solver/element_kernels.hpp>
#include <vca/solver/shape.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace vca::postproc {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

std::vector<int> iron_regions_of(const solver::MagnetostaticSolver& sv) {
  std::vector<int> out;
  const auto& m = sv.mesh();
  for (std::size_t k = 0; k < m.regions.size(); ++k)
    if (sv.laws()[k].iron && m.regions[k].kind != mesh::RegionKind::Shell) out.push_back(static_cast<int>(k));
  return out;
}

std::vector<int> magnet_regions_of(const solver::MagnetostaticSolver& sv) {
  std::vector<int> out;
  for (std::size_t k = 0; k < sv.laws().size(); ++k)
    if (sv.laws()[k].kind == solver::LawKind::Magnet) out.push_back(static_cast<int>(k));
  return out;
}

std::vector<int> concat(std::vector<int> a, const std::vector<int>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

}  // namespace

SaturationAnalyzer::SaturationAnalyzer(const solver::MagnetostaticSolver& sv, const PostprocOptions& options)
    : sv_(sv), disc_(options.disc_diameter), margin_(options.demag_margin), threshold_(options.sat_threshold),
      iron_regions_(iron_regions_of(sv)),
      magnet_regions_(magnet_regions_of(sv)),
      sampler_(sv.mesh(), concat(iron_regions_, magnet_regions_), options.spacing()) {
  const auto& mats = sv.problem().materials;
  for (const int reg : iron_regions_) {
    const auto& law = sv.laws()[static_cast<std::size_t>(reg)];
    knee_.push_back(options.knee(mats.at(law.material)));
  }
  for (const int reg : magnet_regions_) {
    const auto& law = sv.laws()[static_cast<std::size_t>(reg)];
    Eigen::Vector2d d = law.Br.norm() > 0 ? Eigen::Vector2d(law.Br / law.Br.norm()) : Eigen::Vector2d(0, 1);
    if (!(law.Br.norm() > 0))
      for (const auto& mg : sv.problem().magnets)
        if (mg.region == reg) d = {std::cos(mg.direction), std::sin(mg.direction)};
    direction_.push_back(d);
    const auto it = mats.find(law.material);
    H_knee_.push_back(it != mats.end() ? it->second.H_knee : 0.0);
  }
}

std::vector<double> SaturationAnalyzer::iron_element_B(const Eigen::VectorXd& A) const {
  const auto& mesh = sv_.mesh();
  std::vector<double> out(mesh.num_triangles(), nan);
  int nodes[solver::max_nodes] = {};
  double a[solver::max_nodes];
  for (std::size_t t = 0; t < mesh.num_triangles(); ++t) {
    if (!sv_.laws()[static_cast<std::size_t>(mesh.tri_region[t])].iron) continue;
    const solver::ElementGeometry g = sv_.geometry().element(t);
    const int nb = solver::element_nodes(mesh, t, nodes);
    for (int k = 0; k < nb; ++k) a[k] = A[nodes[k]];
    double s = 0, v = 0;
    for (int q = 0; q < g.nq; ++q) {
      s += g.dV[q] * solver::flux_density_qp(g, a, q).norm();
      v += g.dV[q];
    }
    out[t] = s / v;
  }
  return out;
}

SaturationReport SaturationAnalyzer::analyze(const Eigen::VectorXd& A) const {
  const auto& mesh = sv_.mesh();
  SaturationReport rep;
  std::vector<Eigen::Vector2d> B;
  sampler_.evaluate_B(A, B);
  const double radius = 0.5 * disc_;

  // Pointwise extrema at the quadrature points (T3.12), per region.
  const std::size_t nreg = mesh.regions.size();
  std::vector<double> qmax(nreg, 0.0), qmin(nreg, std::numeric_limits<double>::infinity());
  std::vector<mesh::Point> qmax_at(nreg, mesh::Point(0, 0)), qmin_at(nreg, mesh::Point(0, 0));
  std::vector<Eigen::Vector2d> dir_of(nreg, Eigen::Vector2d(0, 0));
  std::vector<char> kind(nreg, 0);  // 1 iron, 2 magnet
  for (int reg : iron_regions_) kind[static_cast<std::size_t>(reg)] = 1;
  for (std::size_t k = 0; k < magnet_regions_.size(); ++k) {
    kind[static_cast<std::size_t>(magnet_regions_[k])] = 2;
    dir_of[static_cast<std::size_t>(magnet_regions_[k])] = direction_[k];
  }
  int nodes[solver::max_nodes] = {};
  double a[solver::max_nodes];
  for (std::size_t t = 0; t < mesh.num_triangles(); ++t) {
    const auto reg = static_cast<std::size_t>(mesh.tri_region[t]);
    if (kind[reg] == 0) continue;
    const solver::ElementGeometry g = sv_.geometry().element(t);
    const int nb = solver::element_nodes(mesh, t, nodes);
    for (int k = 0; k < nb; ++k) a[k] = A[nodes[k]];
    for (int q = 0; q < g.nq; ++q) {
      const Eigen::Vector2d b = solver::flux_density_qp(g, a, q);
      if (kind[reg] == 1) {
        const double v = b.norm();
        if (v > qmax[reg]) qmax[reg] = v, qmax_at[reg] = {g.r[q], g.z[q]};
      } else {
        const double v = b.dot(dir_of[reg]);
        if (v < qmin[reg]) qmin[reg] = v, qmin_at[reg] = {g.r[q], g.z[q]};
      }
    }
  }

  double V_iron = 0, V_above = 0;
  for (const RegionLattice& L : sampler_.lattices()) {
    const auto reg = static_cast<std::size_t>(L.region);
    if (L.samples.empty()) continue;
    if (kind[reg] == 1) {
      const std::size_t k = static_cast<std::size_t>(
          std::find(iron_regions_.begin(), iron_regions_.end(), L.region) - iron_regions_.begin());
      IronRegionReport ir;
      ir.region = mesh.regions[reg].name;
      ir.material = mesh.regions[reg].material;
      ir.B_knee_T = knee_[k];
      std::vector<double> Babs(L.samples.size());
      // (T3.10): lattice cell volume 2 pi r delta^2.
      double vol = 0, above = 0, mean = 0;
      for (std::size_t i = 0; i < L.samples.size(); ++i) {
        const std::size_t s = L.samples[i];
        Babs[i] = B[s].norm();
        const double dV = 2 * common::constants::pi * sampler_.point(s).x() * L.delta * L.delta;
        vol += dV;
        mean += dV * Babs[i];
        if (Babs[i] > ir.B_knee_T) above += dV;
      }
      ir.volume_m3 = vol;
      ir.fraction_above_knee = above / vol;
      ir.B_mean_T = mean / vol;
      // The pointwise maximum over the quadrature points and the lattice samples both: every disc
      // average is a mean of lattice samples, so B_avg_max_T <= B_max_T always (issue 13.2: with
      // the quadrature points alone the average exceeded it by up to 3.7 % on some designs).
      ir.B_max_T = qmax[reg];
      ir.B_max_at = qmax_at[reg];
      for (std::size_t i = 0; i < L.samples.size(); ++i)
        if (Babs[i] > ir.B_max_T) ir.B_max_T = Babs[i], ir.B_max_at = sampler_.point(L.samples[i]);
      const std::vector<double> avg = sampler_.disc_average(L, Babs, radius);
      double above_avg = 0;
      for (std::size_t i = 0; i < avg.size(); ++i) {
        if (avg[i] > ir.B_avg_max_T) ir.B_avg_max_T = avg[i], ir.B_avg_max_at = sampler_.point(L.samples[i]);
        if (avg[i] > ir.B_knee_T) above_avg += 2 * common::constants::pi * sampler_.point(L.samples[i]).x() * L.delta * L.delta;
      }
      // (T3.16)
      ir.fraction_avg_above_knee = above_avg / vol;
      ir.saturated = ir.fraction_avg_above_knee > threshold_;
      if (ir.fraction_avg_above_knee > rep.sat_region_fraction || rep.sat_region.empty())
        rep.sat_region_fraction = ir.fraction_avg_above_knee, rep.sat_region = ir.region;
      rep.saturated = rep.saturated || ir.saturated;
      V_iron += vol;
      V_above += above;
      if (ir.B_max_T > rep.B_max_iron_T) rep.B_max_iron_T = ir.B_max_T;
      if (ir.B_avg_max_T > rep.B_avg_max_iron_T) rep.B_avg_max_iron_T = ir.B_avg_max_T, rep.B_avg_max_region = ir.region;
      rep.iron.push_back(std::move(ir));
    } else if (kind[reg] == 2) {
      MagnetReport mr;
      mr.region = mesh.regions[reg].name;
      mr.material = mesh.regions[reg].material;
      mr.direction = dir_of[reg];
      const auto& law = sv_.laws()[reg];
      std::vector<double> Br(L.samples.size()), Bz(L.samples.size()), Bd(L.samples.size());
      double vol = 0, mean = 0;
      for (std::size_t i = 0; i < L.samples.size(); ++i) {
        const std::size_t s = L.samples[i];
        Br[i] = B[s][0];
        Bz[i] = B[s][1];
        Bd[i] = B[s].dot(mr.direction);
        const double dV = 2 * common::constants::pi * sampler_.point(s).x() * L.delta * L.delta;
        vol += dV;
        mean += dV * Bd[i];
      }
      mr.Bd_mean_T = mean / vol;
      mr.Bd_min_T = qmin[reg];
      mr.Bd_min_at = qmin_at[reg];
      // (T3.13), (T3.11): the disc average of B.d is (disc average of B).d; its minimum, then the
      // vector average of B on that disc alone for H.d.
      const std::vector<double> ad = sampler_.disc_average(L, Bd, radius);
      std::size_t i_min = 0;
      for (std::size_t i = 1; i < ad.size(); ++i)
        if (ad[i] < ad[i_min]) i_min = i;
      mr.Bd_avg_min_T = ad[i_min];
      mr.Bd_avg_min_at = sampler_.point(L.samples[i_min]);
      const Eigen::Vector2d B_best(sampler_.disc_average_at(L, Br, radius, i_min),
                                   sampler_.disc_average_at(L, Bz, radius, i_min));
      // H is linear in B for the magnet law, so the disc average of H is H(disc average of B).
      mr.Hd_at_min_A_per_m =
          solver::evaluate(law, B_best, mr.Bd_avg_min_at.x(), mr.Bd_avg_min_at.y()).H.dot(mr.direction);
      mr.H_knee_A_per_m = H_knee_[static_cast<std::size_t>(
          std::find(magnet_regions_.begin(), magnet_regions_.end(), L.region) - magnet_regions_.begin())];
      mr.has_knee = mr.H_knee_A_per_m < 0;
      mr.Hd_limit_A_per_m = (1 - margin_) * mr.H_knee_A_per_m;
      // (T3.13)
      mr.demag_ok = !mr.has_knee || mr.Hd_at_min_A_per_m >= mr.Hd_limit_A_per_m;
      rep.magnets.push_back(std::move(mr));
    }
  }
  rep.sat_fraction = V_iron > 0 ? V_above / V_iron : 0.0;
  rep.sat_threshold = threshold_;
  if (rep.iron.empty()) rep.B_max_iron_T = rep.B_avg_max_iron_T = nan;
  rep.Bm_min_T = rep.Hm_min_A_per_m = nan;
  for (const auto& mr : rep.magnets) {
    if (std::isnan(rep.Bm_min_T) || mr.Bd_avg_min_T < rep.Bm_min_T)
      rep.Bm_min_T = mr.Bd_avg_min_T, rep.Hm_min_A_per_m = mr.Hd_at_min_A_per_m;
    rep.demag_ok = rep.demag_ok && mr.demag_ok;
  }
  return rep;
}

}  // namespace vca::postproc
