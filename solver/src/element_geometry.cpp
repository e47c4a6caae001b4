#include <vca/solver/element_geometry.hpp>

#include <vca/common/error.hpp>
#include <vca/solver/shape.hpp>

#include <cmath>
#include <numbers>

#include <fmt/format.h>

namespace vca::solver {

// Isoparametric map x(xi) = sum_k x_k N_k(xi); J = dx/dxi; grad phi = J^{-T} grad_xi phi.
GeometryCache::GeometryCache(const mesh::TriMesh& mesh, const TriangleRule& rule)
    : rule_(rule), n_elem_(mesh.num_triangles()), nb_(mesh.order == 2 ? 6 : 3),
      nq_(static_cast<int>(rule.points.size())) {
  if (mesh.order == 2 && mesh.tri_mid.size() != mesh.tri.size())
    throw common::SolverError("mesh has order 2 but no mid-nodes (tri_mid)");
  const auto nq = static_cast<std::size_t>(nq_), nb = static_cast<std::size_t>(nb_);
  std::vector<ShapeValues> sv;
  N_.resize(nq * nb);
  for (std::size_t q = 0; q < nq; ++q) {
    sv.push_back(shape_functions(mesh.order, rule.points[q].xi, rule.points[q].eta));
    for (std::size_t i = 0; i < nb; ++i) N_[q * nb + i] = sv[q].N[i];
  }
  r_.resize(n_elem_ * nq);
  z_.resize(n_elem_ * nq);
  dV_.resize(n_elem_ * nq);
  G_.resize(n_elem_ * nq * nb * 2);
  int nodes[max_nodes] = {};
  for (std::size_t t = 0; t < n_elem_; ++t) {
    element_nodes(mesh, t, nodes);
    for (std::size_t q = 0; q < nq; ++q) {
      const ShapeValues& s = sv[q];
      double r = 0, z = 0, j11 = 0, j12 = 0, j21 = 0, j22 = 0;  // J = [dr/dxi dr/deta; dz/dxi dz/deta]
      for (std::size_t k = 0; k < nb; ++k) {
        const mesh::Point& p = mesh.nodes[static_cast<std::size_t>(nodes[k])];
        r += p.x() * s.N[k];
        z += p.y() * s.N[k];
        j11 += p.x() * s.dxi[k];
        j12 += p.x() * s.deta[k];
        j21 += p.y() * s.dxi[k];
        j22 += p.y() * s.deta[k];
      }
      const double det = j11 * j22 - j12 * j21;
      if (!(det > 0) || !(r > 0)) {
        const mesh::Point c = mesh.centroid(t);
        throw common::SolverError(fmt::format(
            "element {} (region '{}', centroid r = {:.6g} mm, z = {:.6g} mm) is inverted or degenerate: "
            "det J = {:.3g} m^2 at quadrature point {} (r = {:.6g} mm); check the mesh",
            t, mesh.regions[static_cast<std::size_t>(mesh.tri_region[t])].name, c.x() * 1e3, c.y() * 1e3, det,
            q, r * 1e3));
      }
      const std::size_t iq = t * nq + q;
      r_[iq] = r;
      z_[iq] = z;
      dV_[iq] = rule.points[q].w * det * 2 * std::numbers::pi * r;
      // J^{-T} = 1/det [j22 -j21; -j12 j11]
      for (std::size_t i = 0; i < nb; ++i) {
        const double dr = (j22 * s.dxi[i] - j21 * s.deta[i]) / det;
        const double dz = (-j12 * s.dxi[i] + j11 * s.deta[i]) / det;
        double* g = &G_[(iq * nb + i) * 2];
        g[0] = -dz;
        g[1] = dr + s.N[i] / r;
      }
    }
  }
}

ElementGeometry GeometryCache::element(std::size_t t) const {
  const auto nq = static_cast<std::size_t>(nq_), nb = static_cast<std::size_t>(nb_);
  return {nb_, nq_, &r_[t * nq], &z_[t * nq], &dV_[t * nq], N_.data(), &G_[t * nq * nb * 2]};
}

double GeometryCache::volume(std::size_t t) const {
  double v = 0;
  for (int q = 0; q < nq_; ++q) v += dV_[t * static_cast<std::size_t>(nq_) + static_cast<std::size_t>(q)];
  return v;
}

}  // namespace vca::solver
