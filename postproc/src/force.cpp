#include <vca/postproc/force.hpp>

#include <vca/common/constants.hpp>
#include <vca/solver/element_kernels.hpp>
#include <vca/solver/shape.hpp>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

namespace vca::postproc {

using common::constants::nu0;

std::vector<char> covered_elements(const mesh::TriMesh& mesh, const solver::CoilQuadrature& q) {
  std::vector<char> out(mesh.num_triangles(), 0);
  for (const auto& p : q.points) out[p.at.element] = 1;
  return out;
}

// (T3.3) free air: mu_r = 1 linear law, current-free, not the shell.
std::vector<char> free_air_elements(const solver::MagnetostaticSolver& sv, std::size_t driven_coil) {
  const mesh::TriMesh& mesh = sv.mesh();
  std::vector<char> out(mesh.num_triangles(), 0);
  std::vector<char> region_air(mesh.regions.size(), 0);
  for (std::size_t k = 0; k < mesh.regions.size(); ++k) {
    const solver::MaterialLaw& law = sv.laws()[k];
    region_air[k] = mesh.regions[k].kind != mesh::RegionKind::Shell && law.kind == solver::LawKind::Linear &&
                    std::abs(law.nu - nu0) <= 1e-9 * nu0;
  }
  for (std::size_t t = 0; t < mesh.num_triangles(); ++t)
    out[t] = region_air[static_cast<std::size_t>(mesh.tri_region[t])];
  for (std::size_t c = 0; c < sv.problem().coils.size(); ++c)
    if (c != driven_coil)
      for (const auto& p : sv.coil_quadrature(c).points) out[p.at.element] = 0;
  return out;
}

// (T3.4) g = 1 on the moving part, 0 on other material, the outer boundary and beyond the band;
// planar Laplace  int grad g . grad v dA = 0  on the free vertices (P1 on the vertex triangles).
StressWeight stress_weight(const mesh::TriMesh& mesh, const std::vector<char>& moving, const std::vector<char>& free,
                           double band) {
  const std::size_t nv = mesh.num_vertices, ne = mesh.num_triangles();
  StressWeight w;
  w.g.assign(nv, 0.0);
  enum : char { Free = 0, One = 1, Zero = 2 };
  std::vector<char> state(nv, Free);
  std::vector<char> touches_one(nv, 0), touches_zero(nv, 0);
  double r0 = 1e300, r1 = -1e300, z0 = 1e300, z1 = -1e300;
  std::size_t n_moving = 0;
  for (std::size_t t = 0; t < ne; ++t) {
    if (moving[t]) {
      ++n_moving;
      for (int v : mesh.tri[t]) {
        touches_one[static_cast<std::size_t>(v)] = 1;
        const mesh::Point& p = mesh.nodes[static_cast<std::size_t>(v)];
        r0 = std::min(r0, p.x()), r1 = std::max(r1, p.x()), z0 = std::min(z0, p.y()), z1 = std::max(z1, p.y());
      }
    } else if (!free[t]) {
      for (int v : mesh.tri[t]) touches_zero[static_cast<std::size_t>(v)] = 1;
    }
  }
  if (n_moving == 0) {
    w.valid = false;
    w.reason = "the moving part covers no element";
    return w;
  }
  for (const auto& e : mesh.boundary)
    if (e.tag == mesh::BoundaryTag::Outer)
      for (int v : e.v) touches_zero[static_cast<std::size_t>(v)] = 1;
  for (std::size_t v = 0; v < nv; ++v) {
    if (touches_one[v] && touches_zero[v]) {
      const mesh::Point& p = mesh.nodes[v];
      w.valid = false;
      w.reason = fmt::format("the moving part touches non-air material or the outer boundary at r = {:.4g} mm, "
                             "z = {:.4g} mm: no air band surrounds it", p.x() * 1e3, p.y() * 1e3);
      return w;
    }
    if (touches_one[v]) state[v] = One;
    else if (touches_zero[v]) state[v] = Zero;
    else if (band > 0) {
      const mesh::Point& p = mesh.nodes[v];
      const double dr = std::max({r0 - p.x(), 0.0, p.x() - r1}), dz = std::max({z0 - p.y(), 0.0, p.y() - z1});
      if (std::hypot(dr, dz) > band) state[v] = Zero;
    }
  }
  std::vector<int> index(nv, -1);
  int n = 0;
  for (std::size_t v = 0; v < nv; ++v) {
    if (state[v] == One) w.g[v] = 1.0;
    if (state[v] == Free) index[v] = n++;
  }
  w.free_vertices = static_cast<std::size_t>(n);
  if (n > 0) {
    std::vector<Eigen::Triplet<double>> trip;
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
    for (std::size_t t = 0; t < ne; ++t) {
      const auto& tv = mesh.tri[t];
      if (index[static_cast<std::size_t>(tv[0])] < 0 && index[static_cast<std::size_t>(tv[1])] < 0 &&
          index[static_cast<std::size_t>(tv[2])] < 0)
        continue;
      // P1 stiffness: K_ij = (b_i b_j + c_i c_j) / (4 A), b_i = z_j - z_k, c_i = r_k - r_j.
      const mesh::Point* p[3];
      for (int k = 0; k < 3; ++k) p[k] = &mesh.nodes[static_cast<std::size_t>(tv[static_cast<std::size_t>(k)])];
      double b[3], c[3];
      for (int i = 0; i < 3; ++i) {
        const int j = (i + 1) % 3, k = (i + 2) % 3;
        b[i] = p[j]->y() - p[k]->y();
        c[i] = p[k]->x() - p[j]->x();
      }
      const double area4 = 2 * ((p[1]->x() - p[0]->x()) * (p[2]->y() - p[0]->y()) -
                                (p[2]->x() - p[0]->x()) * (p[1]->y() - p[0]->y()));
      for (int i = 0; i < 3; ++i) {
        const int I = index[static_cast<std::size_t>(tv[static_cast<std::size_t>(i)])];
        if (I < 0) continue;
        for (int j = 0; j < 3; ++j) {
          const double kij = (b[i] * b[j] + c[i] * c[j]) / area4;
          const auto vj = static_cast<std::size_t>(tv[static_cast<std::size_t>(j)]);
          const int J = index[vj];
          if (J >= 0) trip.emplace_back(I, J, kij);
          else rhs[I] -= kij * w.g[vj];
        }
      }
    }
    Eigen::SparseMatrix<double> K(n, n);
    K.setFromTriplets(trip.begin(), trip.end());
    // A free component without any Dirichlet vertex (none in practice) would make K singular:
    // a relative diagonal shift of 1e-12 sends such a component to g = 0 and changes the others
    // by ~1e-12.
    double dmax = 0;
    for (int i = 0; i < n; ++i) dmax = std::max(dmax, K.coeff(i, i));
    for (int i = 0; i < n; ++i) K.coeffRef(i, i) += 1e-12 * dmax;
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(K);
    if (ldlt.info() != Eigen::Success) {
      w.valid = false;
      w.reason = "the Laplace problem of the stress-tensor weight could not be factorised";
      return w;
    }
    const Eigen::VectorXd x = ldlt.solve(rhs);
    for (std::size_t v = 0; v < nv; ++v)
      if (index[v] >= 0) w.g[v] = std::clamp(x[index[v]], 0.0, 1.0);
  }
  for (std::size_t t = 0; t < ne; ++t) {
    const auto& tv = mesh.tri[t];
    const double g0 = w.g[static_cast<std::size_t>(tv[0])];
    if (w.g[static_cast<std::size_t>(tv[1])] != g0 || w.g[static_cast<std::size_t>(tv[2])] != g0) w.band.push_back(t);
  }
  return w;
}

// (T3.2) with g = sum_k g_k l_k on the element (barycentrics l_k, isoparametric map):
// grad g = J^{-T} (g1 - g0, g2 - g0).
double stress_tensor_force_z(const mesh::TriMesh& mesh, const solver::GeometryCache& geo, const StressWeight& w,
                             const Eigen::VectorXd& A) {
  if (!w.valid) return std::numeric_limits<double>::quiet_NaN();
  const solver::TriangleRule& rule = geo.rule();
  const int order = mesh.order;
  std::vector<solver::ShapeValues> sv;
  for (const auto& q : rule.points) sv.push_back(solver::shape_functions(order, q.xi, q.eta));
  double F = 0;
  int nodes[solver::max_nodes] = {};
  double a[solver::max_nodes];
  for (const std::size_t t : w.band) {
    const solver::ElementGeometry g = geo.element(t);
    const int nb = solver::element_nodes(mesh, t, nodes);
    for (int k = 0; k < nb; ++k) a[k] = A[nodes[k]];
    const auto& tv = mesh.tri[t];
    const double g0 = w.g[static_cast<std::size_t>(tv[0])];
    const double gxi = w.g[static_cast<std::size_t>(tv[1])] - g0, geta = w.g[static_cast<std::size_t>(tv[2])] - g0;
    for (int q = 0; q < g.nq; ++q) {
      const solver::ShapeValues& s = sv[static_cast<std::size_t>(q)];
      double j11 = 0, j12 = 0, j21 = 0, j22 = 0;
      for (int k = 0; k < nb; ++k) {
        const mesh::Point& p = mesh.nodes[static_cast<std::size_t>(nodes[k])];
        const auto ks = static_cast<std::size_t>(k);
        j11 += p.x() * s.dxi[ks], j12 += p.x() * s.deta[ks], j21 += p.y() * s.dxi[ks], j22 += p.y() * s.deta[ks];
      }
      const double det = j11 * j22 - j12 * j21;
      const double dg_dr = (j22 * gxi - j21 * geta) / det, dg_dz = (-j12 * gxi + j11 * geta) / det;
      const Eigen::Vector2d B = solver::flux_density_qp(g, a, q);
      const double T_rz = nu0 * B[0] * B[1];
      const double T_zz = 0.5 * nu0 * (B[1] * B[1] - B[0] * B[0]);
      F -= g.dV[q] * (T_rz * dg_dr + T_zz * dg_dz);
    }
  }
  return F;
}

// (T3.6) Lagrange three-point derivatives, h1 = x_i - x_{i-1}, h2 = x_{i+1} - x_i:
//   inside  y'_i = -h2/(h1 (h1+h2)) y_{i-1} + (h2-h1)/(h1 h2) y_i + h1/(h2 (h1+h2)) y_{i+1}
//   start   y'_0 = -(2h1+h2)/(h1 (h1+h2)) y_0 + (h1+h2)/(h1 h2) y_1 - h1/(h2 (h1+h2)) y_2
//   end     mirrored. All exact for quadratics (error O(h^2)).
std::vector<double> derivative_3pt(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = x.size();
  std::vector<double> d(n, std::numeric_limits<double>::quiet_NaN());
  if (n < 2) return d;
  if (n == 2) {
    d[0] = d[1] = (y[1] - y[0]) / (x[1] - x[0]);
    return d;
  }
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double h1 = x[i] - x[i - 1], h2 = x[i + 1] - x[i];
    d[i] = -h2 / (h1 * (h1 + h2)) * y[i - 1] + (h2 - h1) / (h1 * h2) * y[i] + h1 / (h2 * (h1 + h2)) * y[i + 1];
  }
  {
    const double h1 = x[1] - x[0], h2 = x[2] - x[1];
    d[0] = -(2 * h1 + h2) / (h1 * (h1 + h2)) * y[0] + (h1 + h2) / (h1 * h2) * y[1] - h1 / (h2 * (h1 + h2)) * y[2];
  }
  {
    const double h1 = x[n - 1] - x[n - 2], h2 = x[n - 2] - x[n - 3];  // backwards
    d[n - 1] = (2 * h1 + h2) / (h1 * (h1 + h2)) * y[n - 1] - (h1 + h2) / (h1 * h2) * y[n - 2] +
               h1 / (h2 * (h1 + h2)) * y[n - 3];
  }
  return d;
}

}  // namespace vca::postproc
