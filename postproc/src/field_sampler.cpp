#include <vca/postproc/field_sampler.hpp>

#include <vca/common/log.hpp>
#include <vca/solver/element_geometry.hpp>
#include <vca/solver/field.hpp>
#include <vca/solver/shape.hpp>

#include <algorithm>
#include <cmath>
#include <memory>

namespace vca::postproc {

namespace {
// True if the P2 mid-nodes of element t are the midpoints of its edges (straight sides), so the
// element is the affine image of the reference triangle.
bool straight(const mesh::TriMesh& mesh, std::size_t t) {
  if (mesh.order == 1) return true;
  const auto& v = mesh.tri[t];
  const auto& mid = mesh.tri_mid[t];
  const double h = std::sqrt(std::abs(mesh.area(t)));
  for (int k = 0; k < 3; ++k) {
    const mesh::Point& a = mesh.nodes[static_cast<std::size_t>(v[static_cast<std::size_t>(k)])];
    const mesh::Point& b = mesh.nodes[static_cast<std::size_t>(v[static_cast<std::size_t>((k + 1) % 3)])];
    if ((mesh.nodes[static_cast<std::size_t>(mid[static_cast<std::size_t>(k)])] - 0.5 * (a + b)).norm() > 1e-12 * h)
      return false;
  }
  return true;
}
}  // namespace

// Lattice cells are assigned to elements by rasterising each element of the region over its
// bounding box (affine inverse, barycentric test; a centre on a shared edge goes to the first
// element in mesh order); curved elements (none from the mesher) are located by PointLocator.
FieldSampler::FieldSampler(const mesh::TriMesh& mesh, const std::vector<int>& regions, double delta,
                           std::size_t max_cells)
    : mesh_(mesh), nb_(mesh.order == 2 ? 6 : 3) {
  std::unique_ptr<solver::PointLocator> locator;
  for (const int reg : regions) {
    // Bounding box of the region's elements.
    double r0 = 1e300, r1 = -1e300, z0 = 1e300, z1 = -1e300;
    bool curved = false;
    for (std::size_t t = 0; t < mesh.num_triangles(); ++t) {
      if (mesh.tri_region[t] != reg) continue;
      curved = curved || !straight(mesh, t);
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
      common::log::warn("sampling region '{}' with spacing {:.4g} mm instead of {:.4g} mm (more than {} lattice cells)",
                mesh.regions[static_cast<std::size_t>(reg)].name, L.delta * 1e3, delta * 1e3, max_cells);
    }
    L.ni = std::max(1, static_cast<int>(std::ceil((r1 - r0) / L.delta - 1e-9)));
    L.nj = std::max(1, static_cast<int>(std::ceil((z1 - z0) / L.delta - 1e-9)));
    // Centre the lattice on the bounding box.
    L.r0 = 0.5 * (r0 + r1) - 0.5 * L.ni * L.delta;
    L.z0 = 0.5 * (z0 + z1) - 0.5 * L.nj * L.delta;
    const auto ni = static_cast<std::size_t>(L.ni);
    auto centre = [&](int i, int j) { return mesh::Point(L.r0 + (i + 0.5) * L.delta, L.z0 + (j + 0.5) * L.delta); };
    // Element and reference coordinates of every covered cell.
    std::vector<solver::ElementPoint> at(ni * static_cast<std::size_t>(L.nj));
    std::vector<char> hit(at.size(), 0);
    if (curved) {
      if (!locator) locator = std::make_unique<solver::PointLocator>(mesh);
      for (int j = 0; j < L.nj; ++j)
        for (int i = 0; i < L.ni; ++i) {
          const auto e = locator->locate(centre(i, j));
          if (!e || mesh.tri_region[e->element] != reg) continue;
          const std::size_t c = static_cast<std::size_t>(j) * ni + static_cast<std::size_t>(i);
          at[c] = *e;
          hit[c] = 1;
        }
    } else {
      for (std::size_t t = 0; t < mesh.num_triangles(); ++t) {
        if (mesh.tri_region[t] != reg) continue;
        const mesh::Point& a = mesh.nodes[static_cast<std::size_t>(mesh.tri[t][0])];
        const mesh::Point& b = mesh.nodes[static_cast<std::size_t>(mesh.tri[t][1])];
        const mesh::Point& c = mesh.nodes[static_cast<std::size_t>(mesh.tri[t][2])];
        const double ja = b.x() - a.x(), jb = c.x() - a.x(), jc = b.y() - a.y(), jd = c.y() - a.y();
        const double det = ja * jd - jb * jc;
        const double tol = 1e-12;
        const int i0 = std::max(0, static_cast<int>(std::floor((std::min({a.x(), b.x(), c.x()}) - L.r0) / L.delta - 0.5)));
        const int i1 = std::min(L.ni - 1, static_cast<int>(std::ceil((std::max({a.x(), b.x(), c.x()}) - L.r0) / L.delta - 0.5)));
        const int j0 = std::max(0, static_cast<int>(std::floor((std::min({a.y(), b.y(), c.y()}) - L.z0) / L.delta - 0.5)));
        const int j1 = std::min(L.nj - 1, static_cast<int>(std::ceil((std::max({a.y(), b.y(), c.y()}) - L.z0) / L.delta - 0.5)));
        for (int j = j0; j <= j1; ++j)
          for (int i = i0; i <= i1; ++i) {
            const std::size_t cell = static_cast<std::size_t>(j) * ni + static_cast<std::size_t>(i);
            if (hit[cell]) continue;
            const mesh::Point d = centre(i, j) - a;
            const double xi = (jd * d.x() - jb * d.y()) / det, eta = (-jc * d.x() + ja * d.y()) / det;
            if (xi < -tol || eta < -tol || xi + eta > 1 + tol) continue;
            at[cell] = {t, std::clamp(xi, 0.0, 1.0), std::clamp(eta, 0.0, 1.0)};
            hit[cell] = 1;
          }
      }
    }
    L.sample_of_cell.assign(at.size(), -1);
    for (int j = 0; j < L.nj; ++j)
      for (int i = 0; i < L.ni; ++i) {
        const std::size_t cell = static_cast<std::size_t>(j) * ni + static_cast<std::size_t>(i);
        const mesh::Point p = centre(i, j);
        if (!hit[cell] || p.x() <= 0) continue;
        const std::size_t s = element_.size();
        L.sample_of_cell[cell] = static_cast<int>(s);
        L.samples.push_back(s);
        point_.push_back(p);
        element_.push_back(at[cell].element);
        // G_i = (-d phi_i/dz, d phi_i/dr + phi_i / r) at the point (T2.2).
        int nd[solver::max_nodes] = {};
        solver::element_nodes(mesh, at[cell].element, nd);
        const solver::ShapeValues sv = solver::shape_functions(mesh.order, at[cell].xi, at[cell].eta);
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

// (T3.11) mean of v over the region's samples with |p - c| <= radius: the disc is the union of
// lattice rows j + dj, |dj| <= radius/delta, each a span |di| <= w(dj); row prefix sums of the
// value and of the region indicator give every span in O(1).
std::vector<double> FieldSampler::disc_average(const RegionLattice& L, const std::vector<double>& v,
                                               double radius) const {
  const auto ni = static_cast<std::size_t>(L.ni), nj = static_cast<std::size_t>(L.nj);
  std::vector<double> sum((ni + 1) * nj, 0.0), cnt((ni + 1) * nj, 0.0);
  std::size_t local = 0;  // samples were numbered in this same (j, i) order
  for (std::size_t j = 0; j < nj; ++j)
    for (std::size_t i = 0; i < ni; ++i) {
      const bool in = L.sample_of_cell[j * ni + i] >= 0;
      const std::size_t k = j * (ni + 1) + i;
      sum[k + 1] = sum[k] + (in ? v[local] : 0.0);
      cnt[k + 1] = cnt[k] + (in ? 1.0 : 0.0);
      local += in;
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

double FieldSampler::disc_average_at(const RegionLattice& L, const std::vector<double>& v, double radius,
                                     std::size_t i) const {
  // Local sample numbers of the cells (the order of L.samples).
  const auto ni = static_cast<std::size_t>(L.ni);
  const std::size_t s0 = L.samples.front();
  const mesh::Point& c = point_[L.samples[i]];
  const int ic = static_cast<int>(std::floor((c.x() - L.r0) / L.delta)), jc = static_cast<int>(std::floor((c.y() - L.z0) / L.delta));
  const int m = static_cast<int>(std::floor(radius / L.delta));
  double s = 0, n = 0;
  for (int dj = -m; dj <= m; ++dj) {
    const int j = jc + dj;
    if (j < 0 || j >= L.nj) continue;
    const double w = std::sqrt(std::max(0.0, radius * radius - dj * L.delta * dj * L.delta));
    const int h = static_cast<int>(std::floor(w / L.delta + 1e-12));
    for (int ii = std::max(0, ic - h); ii <= std::min(L.ni - 1, ic + h); ++ii) {
      const int smp = L.sample_of_cell[static_cast<std::size_t>(j) * ni + static_cast<std::size_t>(ii)];
      if (smp < 0) continue;
      s += v[static_cast<std::size_t>(smp) - s0];
      n += 1;
    }
  }
  return s / n;
}

}  // namespace vca::postproc
