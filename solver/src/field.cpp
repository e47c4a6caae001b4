#include <vca/solver/field.hpp>

#include <Eigen/LU>

#include <vca/solver/element_geometry.hpp>
#include <vca/solver/quadrature.hpp>
#include <vca/solver/shape.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace vca::solver {

namespace {

struct LocalField {
  double r, z, A, dA_dr, dA_dz;
};

// Isoparametric evaluation of A_h and its physical gradient at a reference point.
LocalField local_field(const mesh::TriMesh& mesh, const Eigen::VectorXd& A, const ElementPoint& p) {
  int nodes[max_nodes] = {};
  const int nb = element_nodes(mesh, p.element, nodes);
  const ShapeValues s = shape_functions(mesh.order, p.xi, p.eta);
  double r = 0, z = 0, j11 = 0, j12 = 0, j21 = 0, j22 = 0, a = 0, axi = 0, aeta = 0;
  for (int k = 0; k < nb; ++k) {
    const auto ks = static_cast<std::size_t>(k);
    const mesh::Point& x = mesh.nodes[static_cast<std::size_t>(nodes[k])];
    const double ak = A[nodes[k]];
    r += x.x() * s.N[ks];
    z += x.y() * s.N[ks];
    j11 += x.x() * s.dxi[ks];
    j12 += x.x() * s.deta[ks];
    j21 += x.y() * s.dxi[ks];
    j22 += x.y() * s.deta[ks];
    a += ak * s.N[ks];
    axi += ak * s.dxi[ks];
    aeta += ak * s.deta[ks];
  }
  const double det = j11 * j22 - j12 * j21;
  return {r, z, a, (j22 * axi - j21 * aeta) / det, (-j12 * axi + j11 * aeta) / det};
}

}  // namespace

double potential_at(const mesh::TriMesh& mesh, const Eigen::VectorXd& A, const ElementPoint& p) {
  return local_field(mesh, A, p).A;
}

mesh::Point physical_point(const mesh::TriMesh& mesh, const ElementPoint& p) {
  int nodes[max_nodes] = {};
  const int nb = element_nodes(mesh, p.element, nodes);
  const ShapeValues s = shape_functions(mesh.order, p.xi, p.eta);
  mesh::Point x(0, 0);
  for (int k = 0; k < nb; ++k) x += s.N[static_cast<std::size_t>(k)] * mesh.nodes[static_cast<std::size_t>(nodes[k])];
  return x;
}

// (T2.2); on the axis B_z = lim (dA/dr + A/r) = 2 dA/dr because A_h = 0 there.
Eigen::Vector2d flux_density_at(const mesh::TriMesh& mesh, const Eigen::VectorXd& A, const ElementPoint& p) {
  const LocalField f = local_field(mesh, A, p);
  const double h = std::sqrt(std::abs(mesh.area(p.element)));
  const double bz = f.r > 1e-12 * h ? f.dA_dr + f.A / f.r : 2 * f.dA_dr;
  return {-f.dA_dz, bz};
}

Eigen::Vector2d element_average_B(const mesh::TriMesh& mesh, const Eigen::VectorXd& A, std::size_t t) {
  const TriangleRule& rule = triangle_rule(4);
  Eigen::Vector2d sum(0, 0);
  double vol = 0;
  for (const QuadPoint& q : rule.points) {
    const ElementPoint p{t, q.xi, q.eta};
    const LocalField f = local_field(mesh, A, p);
    // dV = w |det J| 2 pi r; |det J| cancels for straight elements but not for curved ones.
    int nodes[max_nodes] = {};
    const int nb = element_nodes(mesh, t, nodes);
    const ShapeValues s = shape_functions(mesh.order, q.xi, q.eta);
    double j11 = 0, j12 = 0, j21 = 0, j22 = 0;
    for (int k = 0; k < nb; ++k) {
      const auto ks = static_cast<std::size_t>(k);
      const mesh::Point& x = mesh.nodes[static_cast<std::size_t>(nodes[k])];
      j11 += x.x() * s.dxi[ks];
      j12 += x.x() * s.deta[ks];
      j21 += x.y() * s.dxi[ks];
      j22 += x.y() * s.deta[ks];
    }
    const double dV = q.w * (j11 * j22 - j12 * j21) * f.r;
    sum += dV * Eigen::Vector2d(-f.dA_dz, f.dA_dr + f.A / f.r);
    vol += dV;
  }
  return sum / vol;
}

std::vector<Eigen::Vector2d> element_average_B(const mesh::TriMesh& mesh, const Eigen::VectorXd& A) {
  std::vector<Eigen::Vector2d> out(mesh.num_triangles());
  for (std::size_t t = 0; t < out.size(); ++t) out[t] = element_average_B(mesh, A, t);
  return out;
}

PointLocator::PointLocator(const mesh::TriMesh& mesh) : mesh_(mesh) {
  double r1 = -1e300, z1 = -1e300;
  r0_ = z0_ = 1e300;
  for (std::size_t i = 0; i < mesh.nodes.size(); ++i) {
    r0_ = std::min(r0_, mesh.nodes[i].x());
    z0_ = std::min(z0_, mesh.nodes[i].y());
    r1 = std::max(r1, mesh.nodes[i].x());
    z1 = std::max(z1, mesh.nodes[i].y());
  }
  // About one element per cell on average.
  const double n = std::max<double>(1.0, std::sqrt(static_cast<double>(mesh.num_triangles())));
  const double w = r1 - r0_, hgt = z1 - z0_;
  const double aspect = w / std::max(hgt, 1e-300);
  nr_ = std::clamp(static_cast<int>(n * std::sqrt(aspect)), 1, 4096);
  nz_ = std::clamp(static_cast<int>(n / std::sqrt(aspect)), 1, 4096);
  dr_ = std::max(w, 1e-300) / nr_;
  dz_ = std::max(hgt, 1e-300) / nz_;
  cells_.resize(static_cast<std::size_t>(nr_) * static_cast<std::size_t>(nz_));
  int nodes[max_nodes] = {};
  for (std::size_t t = 0; t < mesh.num_triangles(); ++t) {
    const int nb = element_nodes(mesh, t, nodes);
    double a0 = 1e300, a1 = -1e300, b0 = 1e300, b1 = -1e300;
    for (int k = 0; k < nb; ++k) {
      const mesh::Point& x = mesh.nodes[static_cast<std::size_t>(nodes[k])];
      a0 = std::min(a0, x.x());
      a1 = std::max(a1, x.x());
      b0 = std::min(b0, x.y());
      b1 = std::max(b1, x.y());
    }
    const int i0 = std::clamp(static_cast<int>((a0 - r0_) / dr_), 0, nr_ - 1);
    const int i1 = std::clamp(static_cast<int>((a1 - r0_) / dr_), 0, nr_ - 1);
    const int j0 = std::clamp(static_cast<int>((b0 - z0_) / dz_), 0, nz_ - 1);
    const int j1 = std::clamp(static_cast<int>((b1 - z0_) / dz_), 0, nz_ - 1);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i)
        cells_[static_cast<std::size_t>(j) * static_cast<std::size_t>(nr_) + static_cast<std::size_t>(i)].push_back(t);
  }
}

std::optional<ElementPoint> PointLocator::locate(const mesh::Point& x) const {
  const int i = static_cast<int>(std::floor((x.x() - r0_) / dr_));
  const int j = static_cast<int>(std::floor((x.y() - z0_) / dz_));
  if (i < -1 || j < -1 || i > nr_ || j > nz_) return std::nullopt;
  const int ic = std::clamp(i, 0, nr_ - 1), jc = std::clamp(j, 0, nz_ - 1);
  const auto& cell = cells_[static_cast<std::size_t>(jc) * static_cast<std::size_t>(nr_) + static_cast<std::size_t>(ic)];
  std::optional<ElementPoint> best;
  double best_violation = 1e300;
  for (const std::size_t t : cell) {
    const mesh::Point& a = mesh_.nodes[static_cast<std::size_t>(mesh_.tri[t][0])];
    const mesh::Point& b = mesh_.nodes[static_cast<std::size_t>(mesh_.tri[t][1])];
    const mesh::Point& c = mesh_.nodes[static_cast<std::size_t>(mesh_.tri[t][2])];
    // Affine inverse from the vertices, then Newton steps on the isoparametric map.
    Eigen::Matrix2d J;
    J << b.x() - a.x(), c.x() - a.x(), b.y() - a.y(), c.y() - a.y();
    Eigen::Vector2d xi = J.inverse() * (x - a);
    if (mesh_.order == 2) {
      for (int it = 0; it < 8; ++it) {
        const ShapeValues s = shape_functions(2, xi[0], xi[1]);
        int nodes[max_nodes] = {};
        element_nodes(mesh_, t, nodes);
        Eigen::Vector2d p(0, 0);
        Eigen::Matrix2d Jq = Eigen::Matrix2d::Zero();
        for (std::size_t k = 0; k < 6; ++k) {
          const mesh::Point& y = mesh_.nodes[static_cast<std::size_t>(nodes[k])];
          p += s.N[k] * y;
          Jq(0, 0) += y.x() * s.dxi[k];
          Jq(0, 1) += y.x() * s.deta[k];
          Jq(1, 0) += y.y() * s.dxi[k];
          Jq(1, 1) += y.y() * s.deta[k];
        }
        const Eigen::Vector2d d = Jq.inverse() * (x - p);
        xi += d;
        if (d.norm() < 1e-14) break;
      }
    }
    const double violation = std::max({-xi[0], -xi[1], xi[0] + xi[1] - 1, 0.0});
    if (violation < best_violation) {
      best_violation = violation;
      best = ElementPoint{t, std::clamp(xi[0], 0.0, 1.0), std::clamp(xi[1], 0.0, 1.0)};
      if (best->xi + best->eta > 1) {
        const double s = best->xi + best->eta;
        best->xi /= s;
        best->eta /= s;
      }
    }
    if (violation == 0) break;
  }
  if (!best || best_violation > 1e-9) return std::nullopt;
  return best;
}

Eigen::Vector2d flux_density_at(const mesh::TriMesh& mesh, const PointLocator& locator,
                                const Eigen::VectorXd& A, const mesh::Point& x) {
  const auto p = locator.locate(x);
  if (!p) throw std::out_of_range(fmt::format("point (r = {} m, z = {} m) lies outside the mesh", x.x(), x.y()));
  return flux_density_at(mesh, A, *p);
}

}  // namespace vca::solver
