#include "assembler.hpp"

#include <algorithm>

#include <vca/common/assert.hpp>

#include <vca/solver/element_kernels.hpp>

namespace vca::solver {

Assembler::Assembler(const mesh::TriMesh& mesh, const std::vector<MaterialLaw>& laws, const GeometryCache& geo,
                     const DofMap& dofs)
    : mesh_(mesh), laws_(laws), geo_(geo), dofs_(dofs), nb_(geo.nb()) {
  const std::size_t ne = mesh.num_triangles();
  const auto nb = static_cast<std::size_t>(nb_);
  VCA_ASSERT(dofs.dof.size() == mesh.nodes.size(), "dof map of another mesh");
  VCA_ASSERT(mesh.tri_region.size() == ne, "one region per triangle");
  nodes_.resize(ne * nb);
  for (std::size_t t = 0; t < ne; ++t) element_nodes(mesh, t, &nodes_[t * nb]);
  for (const int v : nodes_) VCA_ASSERT(v >= 0 && static_cast<std::size_t>(v) < mesh.nodes.size(), "node id out of range");

  // Pattern: for each column j the rows i <= j coupled to j by some element.
  const std::size_t n = dofs.num_free();
  std::vector<std::vector<int>> cols(n);
  for (std::size_t t = 0; t < ne; ++t)
    for (std::size_t a = 0; a < nb; ++a) {
      const int i = dofs.dof[static_cast<std::size_t>(nodes_[t * nb + a])];
      if (i < 0) continue;
      for (std::size_t b = 0; b < nb; ++b) {
        const int j = dofs.dof[static_cast<std::size_t>(nodes_[t * nb + b])];
        if (j >= i) cols[static_cast<std::size_t>(j)].push_back(i);
      }
    }
  colptr_.assign(n + 1, 0);
  for (std::size_t j = 0; j < n; ++j) {
    auto& c = cols[j];
    c.push_back(static_cast<int>(j));  // the diagonal is always present
    std::sort(c.begin(), c.end());
    c.erase(std::unique(c.begin(), c.end()), c.end());
    colptr_[j + 1] = colptr_[j] + static_cast<int>(c.size());
  }
  rowind_.reserve(static_cast<std::size_t>(colptr_[n]));
  for (const auto& c : cols) rowind_.insert(rowind_.end(), c.begin(), c.end());

  pos_.assign(ne * nb * nb, -1);
  for (std::size_t t = 0; t < ne; ++t)
    for (std::size_t a = 0; a < nb; ++a) {
      const int i = dofs.dof[static_cast<std::size_t>(nodes_[t * nb + a])];
      if (i < 0) continue;
      for (std::size_t b = 0; b < nb; ++b) {
        const int j = dofs.dof[static_cast<std::size_t>(nodes_[t * nb + b])];
        if (j < i) continue;
        // (a, b) with i <= j maps to the upper entry; (b, a) with i < j is skipped (symmetry),
        // and when two local nodes share one dof (never for a valid mesh) both would add.
        if (j == i && b < a) continue;
        const auto first = rowind_.begin() + colptr_[static_cast<std::size_t>(j)];
        const auto last = rowind_.begin() + colptr_[static_cast<std::size_t>(j) + 1];
        const auto at = std::lower_bound(first, last, i);
        VCA_ASSERT(at != last && *at == i, "entry missing from the sparsity pattern");
        pos_[(t * nb + a) * nb + b] = static_cast<int>(at - rowind_.begin());
      }
    }

  for (std::size_t t = 0; t < ne; ++t) {
    VCA_ASSERT(mesh.tri_region[t] >= 0 && static_cast<std::size_t>(mesh.tri_region[t]) < laws.size(),
               "region without a material law");
    (laws[static_cast<std::size_t>(mesh.tri_region[t])].linear() ? linear_ : nonlinear_).push_back(t);
  }
  refresh_linear_elements();
}

// Linear elements: K_e does not depend on A; computed once per geometry.
void Assembler::refresh_linear_elements() {
  const auto nb = static_cast<std::size_t>(nb_);
  Ke_.assign(mesh_.num_triangles() * nb * nb, 0.0);
  double a0[6] = {0, 0, 0, 0, 0, 0};
  for (const std::size_t t : linear_)
    element_jacobian(geo_.element(t), laws_[static_cast<std::size_t>(mesh_.tri_region[t])], a0, &Ke_[t * nb * nb]);
}

void Assembler::jacobian(const Eigen::VectorXd& A, std::vector<double>& values) const {
  const auto nb = static_cast<std::size_t>(nb_);
  VCA_ASSERT(static_cast<std::size_t>(A.size()) == mesh_.nodes.size(), "A has one value per mesh node");
  values.assign(rowind_.size(), 0.0);
  for (const std::size_t t : linear_) {
    const double* K = &Ke_[t * nb * nb];
    const int* p = &pos_[t * nb * nb];
    for (std::size_t k = 0; k < nb * nb; ++k)
      if (p[k] >= 0) values[static_cast<std::size_t>(p[k])] += K[k];
  }
  double a[6], K[36];
  for (const std::size_t t : nonlinear_) {
    for (std::size_t k = 0; k < nb; ++k) a[k] = A[nodes_[t * nb + k]];
    element_jacobian(geo_.element(t), laws_[static_cast<std::size_t>(mesh_.tri_region[t])], a, K);
    const int* p = &pos_[t * nb * nb];
    for (std::size_t k = 0; k < nb * nb; ++k)
      if (p[k] >= 0) values[static_cast<std::size_t>(p[k])] += K[k];
  }
}

void Assembler::frozen_matrix(const std::vector<double>& nu_q, std::vector<double>& values) const {
  const auto nb = static_cast<std::size_t>(nb_);
  const auto nq = static_cast<std::size_t>(geo_.nq());
  VCA_ASSERT(nu_q.size() == mesh_.num_triangles() * nq, "nu has one value per quadrature point");
  values.assign(rowind_.size(), 0.0);
  for (const std::size_t t : linear_) {
    const double* K = &Ke_[t * nb * nb];
    const int* p = &pos_[t * nb * nb];
    for (std::size_t k = 0; k < nb * nb; ++k)
      if (p[k] >= 0) values[static_cast<std::size_t>(p[k])] += K[k];
  }
  double K[36];
  for (const std::size_t t : nonlinear_) {
    element_frozen_matrix(geo_.element(t), laws_[static_cast<std::size_t>(mesh_.tri_region[t])], &nu_q[t * nq], K);
    const int* p = &pos_[t * nb * nb];
    for (std::size_t k = 0; k < nb * nb; ++k)
      if (p[k] >= 0) values[static_cast<std::size_t>(p[k])] += K[k];
  }
}

void Assembler::internal_force(const Eigen::VectorXd& A, Eigen::VectorXd& f) const {
  const auto nb = static_cast<std::size_t>(nb_);
  VCA_ASSERT(static_cast<std::size_t>(A.size()) == mesh_.nodes.size(), "A has one value per mesh node");
  f.setZero(static_cast<Eigen::Index>(mesh_.nodes.size()));
  double a[6], r[6];
  for (const std::size_t t : linear_) {
    const int* nd = &nodes_[t * nb];
    for (std::size_t k = 0; k < nb; ++k) a[k] = A[nd[k]];
    const double* K = &Ke_[t * nb * nb];
    for (std::size_t i = 0; i < nb; ++i) {
      double s = 0;
      for (std::size_t j = 0; j < nb; ++j) s += K[i * nb + j] * a[j];
      f[nd[i]] += s;
    }
  }
  for (const std::size_t t : nonlinear_) {
    const int* nd = &nodes_[t * nb];
    for (std::size_t k = 0; k < nb; ++k) a[k] = A[nd[k]];
    element_residual(geo_.element(t), laws_[static_cast<std::size_t>(mesh_.tri_region[t])], a, r);
    for (std::size_t i = 0; i < nb; ++i) f[nd[i]] += r[i];
  }
}

Eigen::VectorXd Assembler::magnet_load() const {
  const auto nb = static_cast<std::size_t>(nb_);
  Eigen::VectorXd F = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(mesh_.nodes.size()));
  for (std::size_t t = 0; t < mesh_.num_triangles(); ++t) {
    const MaterialLaw& law = laws_[static_cast<std::size_t>(mesh_.tri_region[t])];
    if (law.kind != LawKind::Magnet) continue;
    const ElementGeometry g = geo_.element(t);
    const Eigen::Vector2d M = law.nu * law.Br;  // nu_m Br d [A/m]
    for (int q = 0; q < g.nq; ++q) {
      const double* G = g.G + static_cast<std::ptrdiff_t>(q) * g.nb * 2;
      for (int i = 0; i < g.nb; ++i)
        F[nodes_[t * nb + static_cast<std::size_t>(i)]] += g.dV[q] * (M[0] * G[2 * i] + M[1] * G[2 * i + 1]);
    }
  }
  return F;
}

}  // namespace vca::solver
