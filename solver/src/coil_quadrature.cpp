#include <vca/solver/coil_quadrature.hpp>

#include <vca/common/error.hpp>
#include <vca/solver/element_geometry.hpp>
#include <vca/solver/quadrature.hpp>
#include <vca/solver/shape.hpp>

#include <algorithm>
#include <cmath>

#include <Eigen/LU>
#include <numbers>

#include <fmt/format.h>

namespace vca::solver {

namespace {

// Keep the part of a convex polygon where s(p) = sign * (p[axis] - value) >= 0.
std::vector<mesh::Point> clip_half_plane(const std::vector<mesh::Point>& poly, int axis, double value, double sign) {
  std::vector<mesh::Point> out;
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) {
    const mesh::Point& p = poly[i];
    const mesh::Point& q = poly[(i + 1) % n];
    const double sp = sign * (p[axis] - value), sq = sign * (q[axis] - value);
    if (sp >= 0) out.push_back(p);
    if ((sp >= 0) != (sq >= 0)) {
      const double t = sp / (sp - sq);
      mesh::Point x = p + t * (q - p);
      x[axis] = value;  // exactly on the clipping line
      out.push_back(x);
    }
  }
  return out;
}

bool is_affine(const mesh::TriMesh& mesh, std::size_t t) {
  if (mesh.order == 1) return true;
  const auto& v = mesh.tri[t];
  const auto& m = mesh.tri_mid[t];
  const double h = std::sqrt(std::abs(mesh.area(t)));
  for (int k = 0; k < 3; ++k) {
    const mesh::Point mid = 0.5 * (mesh.nodes[static_cast<std::size_t>(v[static_cast<std::size_t>(k)])] +
                                   mesh.nodes[static_cast<std::size_t>(v[static_cast<std::size_t>((k + 1) % 3)])]);
    if ((mesh.nodes[static_cast<std::size_t>(m[static_cast<std::size_t>(k)])] - mid).norm() > 1e-10 * h) return false;
  }
  return true;
}

}  // namespace

std::vector<mesh::Point> clip_triangle(const mesh::Point& a, const mesh::Point& b, const mesh::Point& c,
                                       const mesh::Box& box) {
  std::vector<mesh::Point> poly{a, b, c};
  poly = clip_half_plane(poly, 0, box.r0, +1);
  if (poly.empty()) return poly;
  poly = clip_half_plane(poly, 0, box.r1, -1);
  if (poly.empty()) return poly;
  poly = clip_half_plane(poly, 1, box.z0, +1);
  if (poly.empty()) return poly;
  poly = clip_half_plane(poly, 1, box.z1, -1);
  return poly;
}

// (T2.19): unwindowed coils use the element rule on the isoparametric element; windowed coils
// integrate over clip(T, window), fan-triangulated, mapped back to the parent's reference
// coordinates by the inverse affine map.
int coil_quadrature_degree(int order) { return std::max(4, order + 2); }

CoilQuadrature coil_quadrature(const mesh::TriMesh& mesh, const mesh::Coil& coil, int degree) {
  const TriangleRule& rule = triangle_rule(degree);
  CoilQuadrature cq;
  for (std::size_t t = 0; t < mesh.num_triangles(); ++t) {
    if (mesh.tri_region[t] != coil.region) continue;
    if (!coil.window) {
      int nodes[max_nodes] = {};
      const int nb = element_nodes(mesh, t, nodes);
      for (const QuadPoint& q : rule.points) {
        const ShapeValues s = shape_functions(mesh.order, q.xi, q.eta);
        double r = 0, j11 = 0, j12 = 0, j21 = 0, j22 = 0;
        for (int k = 0; k < nb; ++k) {
          const auto ks = static_cast<std::size_t>(k);
          const mesh::Point& x = mesh.nodes[static_cast<std::size_t>(nodes[k])];
          r += x.x() * s.N[ks];
          j11 += x.x() * s.dxi[ks];
          j12 += x.x() * s.deta[ks];
          j21 += x.y() * s.dxi[ks];
          j22 += x.y() * s.deta[ks];
        }
        const double dA = q.w * (j11 * j22 - j12 * j21);
        cq.points.push_back({{t, q.xi, q.eta}, dA * 2 * std::numbers::pi * r});
        cq.area += dA;
        cq.volume += cq.points.back().dV;
      }
      continue;
    }
    const mesh::Point& a = mesh.nodes[static_cast<std::size_t>(mesh.tri[t][0])];
    const mesh::Point& b = mesh.nodes[static_cast<std::size_t>(mesh.tri[t][1])];
    const mesh::Point& c = mesh.nodes[static_cast<std::size_t>(mesh.tri[t][2])];
    const std::vector<mesh::Point> poly = clip_triangle(a, b, c, *coil.window);
    if (poly.size() < 3) continue;
    if (!is_affine(mesh, t))
      throw common::SolverError(fmt::format("coil '{}': window cuts element {}, which is curved; windows need "
                                    "straight-sided elements in the band region", coil.name, t));
    Eigen::Matrix2d J;
    J << b.x() - a.x(), c.x() - a.x(), b.y() - a.y(), c.y() - a.y();
    const Eigen::Matrix2d Jinv = J.inverse();
    for (std::size_t k = 1; k + 1 < poly.size(); ++k) {
      const mesh::Point& p0 = poly[0];
      const mesh::Point& p1 = poly[k];
      const mesh::Point& p2 = poly[k + 1];
      const double det = (p1.x() - p0.x()) * (p2.y() - p0.y()) - (p2.x() - p0.x()) * (p1.y() - p0.y());
      if (!(det > 0)) continue;  // degenerate sliver of the fan (zero area)
      for (const QuadPoint& q : rule.points) {
        const mesh::Point x = p0 + q.xi * (p1 - p0) + q.eta * (p2 - p0);
        const Eigen::Vector2d ref = Jinv * (x - a);
        const double dA = q.w * det;
        cq.points.push_back({{t, ref[0], ref[1]}, dA * 2 * std::numbers::pi * x.x()});
        cq.area += dA;
        cq.volume += cq.points.back().dV;
      }
    }
  }
  return cq;
}

double coil_flux_linkage(const mesh::TriMesh& mesh, const CoilQuadrature& q, const mesh::Coil& coil,
                         const Eigen::VectorXd& A) {
  double s = 0;
  for (const CoilPoint& p : q.points) s += p.dV * potential_at(mesh, A, p.at);
  const double area = coil.area > 0 ? coil.area : q.area;
  return coil.turns / area * s;
}

double coil_force_z(const mesh::TriMesh& mesh, const CoilQuadrature& q, const mesh::Coil& coil,
                    const Eigen::VectorXd& A) {
  double s = 0;
  for (const CoilPoint& p : q.points) s += p.dV * flux_density_at(mesh, A, p.at)[0];
  const double area = coil.area > 0 ? coil.area : q.area;
  return -coil.turns * coil.current / area * s;
}

}  // namespace vca::solver
