#include <vca/postproc/field_sampler.hpp>

#include <vca/common/log.hpp>
#include <vca/solver/element_geometry.hpp>
#include <vca/solver/field.hpp>
#include <vca/solver/shape.hpp>

#include <algorithm>
#include <cmath>

namespace vca::postproc {

FieldSampler::FieldSampler(const mesh::TriMesh& mesh, const std::vector<int>& regions, double delta,
                           std::size_t max_cells)
    : mesh_(mesh), nb_(mesh.order == 2 ? 6 : 3) {
  const solver::PointLocator locator(mesh);
  for (const int reg : regions) {
    // Bounding box of the region's elements.
    double r0 = 1e300, r1 = -1e300, z0 = 1e300, z1 = -1e300;
    for (std::size_t t = 0; t < mesh.num_triangles(); ++t) {
      if (mesh.tri_region[t] != reg) continue;
      for (int v : mesh.tri[t]) {
        const mesh::Point& p = mesh.nodes[static_cast<std::size_t>(v)];
        r0 = std::min(r0, p.x()), r1 = std::max(r1, p.x()), z0 = std::min(z0, p.y()), z1 = std::max(z1, p.y());
      }
    }
    if (!(r1 > r0) || !(z1 > z0)) continue;
    RegionLattice L;
    L.region = reg;
    L.delta = delta;
    const double cells = (r1 - r0) * (z1 - z0) / (delta * delta);
    if (cells > static_cast<double>(max_cells)) {
      L.delta = delta * std::sqrt(cells / static_cast<double>(max_cells));
      log::warn("sampling region '{}' with spacing {:.4g} mm instead of {:.4g} mm (more than {} lattice cells)",
                mesh.regions[static_cast<std::size_t>(reg)].name, L.delta * 1e3, delta * 1e3, max_cells);
    }
    L.ni = std::max(1, static_cast<int>(std::ceil((r1 - r0) / L.delta - 1e-9)));
    L.nj = std::max(1, static_cast<int>(std::ceil((z1 - z0) / L.delta - 1e-9)));
    // Centre the lattice on the bounding box.
    L.r0 = 0.5 * (r0 + r1) - 0.5 * L.ni * L.delta;
    L.z0 = 0.5 * (z0 + z1) - 0.5 * L.nj * L.delta;
    L.sample_of_cell.assign(static_cast<std::size_t>(L.ni) * static_cast<std::size_t>(L.nj), -1);
    for (int j = 0; j < L.nj; ++j)
      for (int i = 0; i < L.ni; ++i) {
        const mesh::Point p(L.r0 + (i + 0.5) * L.delta, L.z0 + (j + 0.5) * L.delta);
        if (p.x() <= 0) continue;
        const auto at = locator.locate(p);
        if (!at || mesh.tri_region[at->element] != reg) continue;
        const std::size_t s = element_.size();
        L.sample_of_cell[static_cast<std::size_t>(j) * static_cast<std::size_t>(L.ni) + static_cast<std::size_t>(i)] =
            static_cast<int>(s);
        L.samples.push_back(s);
        point_.push_back(p);
        element_.push_back(at->element);
        // G_i = (-d phi_i/dz, d phi_i/dr + phi_i / r) at the point (T2.2).
        int nd[solver::max_nodes] = {};
        solver::element_nodes(mesh, at->element, nd);
        const solver::ShapeValues sv = solver::shape_functions(mesh.order, at->xi, at->eta);
        double j11 = 0, j12 = 0, j21 = 0, j22 = 0;
        for (int k = 0; k < nb_; ++k) {
          const mesh::Point& x = mesh.nodes[static_cast<std::size_t>(nd[k])];
          const auto ks = static_cast<std::size_t>(k);
          j11 += x.x() * sv.dxi[ks], j12 += x.x() * sv.deta[ks], j21 += x.y() * sv.dxi[ks], j22 += x.y() * sv.deta[ks];
        }
        const double det = j11 * j22 - j12 * j21;
        for (int k = 0; k < nb_; ++k) {
          const auto ks = static_cast<std::size_t>(k);
          const double dr = (j22 * sv.dxi[ks] - j21 * sv.deta[ks]) / det;
          const double dz = (-j12 * sv.dxi[ks] + j11 * sv.deta[ks]) / det;
          nodes_.push_back(nd[k]);
          G_.push_back(-dz);
          G_.push_back(dr + sv.N[ks] / p.x());
        }
      }
    lattices_.push_back(std::move(L));
  }
}

void FieldSampler::evaluate_B(const Eigen::VectorXd& A, std::vector<Eigen::Vector2d>& B) const {
  const std::size_t n = size();
  B.resize(n);
  const auto nb = static_cast<std::size_t>(nb_);
  for (std::size_t s = 0; s < n; ++s) {
    double br = 0, bz = 0;
    const int* nd = &nodes_[s * nb];
    const double* G = &G_[s * nb * 2];
    for (std::size_t k = 0; k < nb; ++k) {
      const double a = A[nd[k]];
      br += a * G[2 * k];
      bz += a * G[2 * k + 1];
    }
    B[s] = {br, bz};
  }
}

// (T3.10) mean of v over the region's samples with |p - c| <= radius: the disc is the union of
// lattice rows j + dj, |dj| <= radius/delta, each a span |di| <= w(dj); row prefix sums of the
// value and of the region indicator give every span in O(1).
std::vector<double> FieldSampler::disc_average(const RegionLattice& L, const std::vector<double>& v,
                                               double radius) const {
  const auto ni = static_cast<std::size_t>(L.ni), nj = static_cast<std::size_t>(L.nj);
  std::vector<double> sum((ni + 1) * nj, 0.0), cnt((ni + 1) * nj, 0.0);
  for (std::size_t j = 0; j < nj; ++j)
    for (std::size_t i = 0; i < ni; ++i) {
      const int s = L.sample_of_cell[j * ni + i];
      const std::size_t k = j * (ni + 1) + i;
      sum[k + 1] = sum[k] + (s >= 0 ? v[static_cast<std::size_t>(s)] : 0.0);
      cnt[k + 1] = cnt[k] + (s >= 0 ? 1.0 : 0.0);
    }
  const int m = static_cast<int>(std::floor(radius / L.delta));
  std::vector<int> half(static_cast<std::size_t>(2 * m + 1));
  for (int dj = -m; dj <= m; ++dj) {
    const double w = std::sqrt(std::max(0.0, radius * radius - dj * L.delta * dj * L.delta));
    half[static_cast<std::size_t>(dj + m)] = static_cast<int>(std::floor(w / L.delta + 1e-12));
  }
  std::vector<double> out;
  out.reserve(L.samples.size());
  for (int j = 0; j < L.nj; ++j)
    for (int i = 0; i < L.ni; ++i) {
      if (L.sample_of_cell[static_cast<std::size_t>(j) * ni + static_cast<std::size_t>(i)] < 0) continue;
      double s = 0, c = 0;
      for (int dj = -m; dj <= m; ++dj) {
        const int jj = j + dj;
        if (jj < 0 || jj >= L.nj) continue;
        const int h = half[static_cast<std::size_t>(dj + m)];
        const int a = std::max(0, i - h), b = std::min(L.ni, i + h + 1);
        const std::size_t row = static_cast<std::size_t>(jj) * (ni + 1);
        s += sum[row + static_cast<std::size_t>(b)] - sum[row + static_cast<std::size_t>(a)];
        c += cnt[row + static_cast<std::size_t>(b)] - cnt[row + static_cast<std::size_t>(a)];
      }
      out.push_back(s / c);
    }
  return out;
}

}  // namespace vca::postproc
