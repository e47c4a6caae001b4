// Force on a rigid body (body_force.hpp, docs/theory.md (T3.19)).
#include <vca/postproc/body_force.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include <fmt/format.h>

#include <vca/common/constants.hpp>
#include <vca/common/error.hpp>

namespace vca::postproc {

namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

/// Coil indices of the body's parts that name coils.
std::vector<std::size_t> body_coils(const solver::MagnetostaticSolver& sv, const BodySpec& body) {
  std::vector<std::size_t> out;
  const auto& coils = sv.problem().coils;
  for (const auto& part : body.parts)
    for (std::size_t c = 0; c < coils.size(); ++c)
      if (coils[c].name == part) out.push_back(c);
  return out;
}
}  // namespace

std::vector<char> body_elements(const solver::MagnetostaticSolver& sv, const BodySpec& body, const std::string& source,
                                const std::string& key) {
  const mesh::TriMesh& m = sv.mesh();
  std::vector<char> in(m.num_triangles(), 0);
  const auto& coils = sv.problem().coils;
  if (body.parts.empty()) throw common::InputError(source, key, 0, fmt::format("body '{}' has no parts", body.name));
  for (const auto& part : body.parts) {
    bool found = false;
    for (std::size_t k = 0; k < m.regions.size(); ++k)
      if (m.regions[k].name == part && m.regions[k].kind == mesh::RegionKind::Normal) {
        found = true;
        for (std::size_t t = 0; t < m.num_triangles(); ++t)
          if (m.tri_region[t] == static_cast<int>(k)) in[t] = 1;
      }
    for (std::size_t c = 0; c < coils.size(); ++c)
      if (coils[c].name == part) {
        found = true;
        for (const auto& p : sv.coil_quadrature(c).points) in[p.at.element] = 1;
      }
    if (!found) {
      std::string names;
      for (const auto& r : m.regions)
        if (r.kind == mesh::RegionKind::Normal) names += (names.empty() ? "" : ", ") + r.name;
      for (const auto& c : coils) names += ", coil " + c.name;
      throw common::InputError(source, key, 0,
                               fmt::format("body '{}': no region or coil named '{}' (the model has: {})", body.name,
                                           part, names));
    }
  }
  return in;
}

// (T3.3) for a body: free air is current-free mu_r = 1 material outside the body and the shell.
std::vector<char> free_air_around(const solver::MagnetostaticSolver& sv, const std::vector<char>& body) {
  const mesh::TriMesh& m = sv.mesh();
  std::vector<char> out(m.num_triangles(), 0);
  for (std::size_t t = 0; t < m.num_triangles(); ++t) {
    const auto k = static_cast<std::size_t>(m.tri_region[t]);
    const solver::MaterialLaw& law = sv.laws()[k];
    out[t] = !body[t] && m.regions[k].kind != mesh::RegionKind::Shell && law.kind == solver::LawKind::Linear &&
             std::abs(law.nu - common::constants::nu0) <= 1e-9 * common::constants::nu0;
  }
  for (std::size_t c = 0; c < sv.problem().coils.size(); ++c)
    for (const auto& p : sv.coil_quadrature(c).points)
      if (!body[p.at.element]) out[p.at.element] = 0;
  return out;
}

// (T3.2) with the body's weight, and (T3.19): x -> x + delta g(x) e_z moves the body rigidly
// (g = 1 there) and deforms only the free air band (0 < g < 1), so the mesh topology, the other
// bodies and the sources outside the body stay; F_z = dW'/d delta at constant currents, by the
// central difference [W'(+delta) - W'(-delta)] / (2 delta). g is P1 on the vertex triangles, so a
// P2 mid-node moves by the mean of its edge's ends (straight band edges stay straight).
namespace {
// (T3.19) zero-current subtraction: a body exerts no net force on itself, so the field B_0 of the
// sources on one side only (the body's, or the rest's) pulls on nothing when the other side is
// passive (mu_r = 1, current-free in B_0).
bool zero_field_exerts_no_force(const solver::MagnetostaticSolver& sv, const std::vector<char>& in,
                                const ZeroCurrentReference& zero) {
  if (zero.solution == nullptr) return false;
  const mesh::TriMesh& m = sv.mesh();
  const auto& coils = sv.problem().coils;
  if (zero.coil >= coils.size()) return false;
  std::vector<char> coil_in(coils.size(), 0);
  for (std::size_t c = 0; c < coils.size(); ++c)
    for (const auto& p : sv.coil_quadrature(c).points)
      if (in[p.at.element]) coil_in[c] = 1;
  const bool driven_in = coil_in[zero.coil];
  // The passive side: elements (and coils) on the driven coil's side of the body boundary.
  for (std::size_t c = 0; c < coils.size(); ++c)
    if (c != zero.coil && coil_in[c] == driven_in && coils[c].current != 0) return false;
  for (std::size_t t = 0; t < m.num_triangles(); ++t) {
    if (static_cast<bool>(in[t]) != driven_in) continue;
    const auto k = static_cast<std::size_t>(m.tri_region[t]);
    const solver::MaterialLaw& law = sv.laws()[k];
    const bool air = law.kind == solver::LawKind::Shell ||
                     (law.kind == solver::LawKind::Linear && std::abs(law.nu - common::constants::nu0) <= 1e-9 * common::constants::nu0);
    if (!air) return false;
  }
  return true;
}
}  // namespace

BodyForce body_force(const solver::MagnetostaticSolver& sv, const solver::Solution& sol, const BodySpec& body,
                     const BodyForceOptions& options, const ZeroCurrentReference& zero) {
  BodyForce out;
  out.name = body.name;
  const mesh::TriMesh& m = sv.mesh();
  const std::vector<char> in = body_elements(sv, body);
  out.elements = static_cast<std::size_t>(std::count(in.begin(), in.end(), 1));
  const StressWeight w = stress_weight(m, in, free_air_around(sv, in), options.band);
  out.band_elements = w.band.size();
  if (!w.valid) {
    out.valid = false;
    out.reason = w.reason;
    out.F_stress = out.F_stress_raw = out.F_zero_raw = out.F_virtual = nan;
    return out;
  }
  out.subtracted = zero_field_exerts_no_force(sv, in, zero);
  out.F_stress_raw = stress_tensor_force_z(m, sv.geometry(), w, sol.A);
  out.F_zero_raw = zero.solution ? stress_tensor_force_z(m, sv.geometry(), w, zero.solution->A) : nan;
  out.F_stress = out.F_stress_raw - (out.subtracted ? out.F_zero_raw : 0.0);
  out.F_virtual = nan;
  if (!options.virtual_work) return out;

  double hmin = std::numeric_limits<double>::infinity();
  for (const std::size_t t : w.band)
    for (int k = 0; k < 3; ++k) {
      const auto a = static_cast<std::size_t>(m.tri[t][static_cast<std::size_t>(k)]);
      const auto b = static_cast<std::size_t>(m.tri[t][static_cast<std::size_t>((k + 1) % 3)]);
      hmin = std::min(hmin, (m.nodes[a] - m.nodes[b]).norm());
    }
  if (!std::isfinite(hmin)) {
    out.reason = "no air band around the body: no virtual displacement";
    return out;
  }
  out.delta = options.delta_rel * hmin;
  const std::vector<std::size_t> coils = body_coils(sv, body);
  solver::SolverOptions so = options.solver;
  so.newton.rtol_residual = std::min(so.newton.rtol_residual, 1e-12);
  so.newton.rtol_update = std::min(so.newton.rtol_update, 1e-10);
  so.newton.max_iterations = std::max(so.newton.max_iterations, 60);
  // One deformed copy of the mesh and one solver on it for every virtual displacement: the
  // topology is the same, so the pattern and the symbolic factorisation are made once
  // (MagnetostaticSolver::update_geometry).
  mesh::TriMesh md = m;
  std::unique_ptr<solver::MagnetostaticSolver> s2;
  auto coenergy = [&](double d, const solver::Solution& base, bool zero_current) {
    for (std::size_t v = 0; v < m.num_vertices; ++v) md.nodes[v].y() = m.nodes[v].y() + d * w.g[v];
    if (m.order == 2)
      for (std::size_t t = 0; t < m.num_triangles(); ++t)
        for (std::size_t k = 0; k < 3; ++k) {
          const auto mid = static_cast<std::size_t>(m.tri_mid[t][k]);
          const double g = 0.5 * (w.g[static_cast<std::size_t>(m.tri[t][k])] + w.g[static_cast<std::size_t>(m.tri[t][(k + 1) % 3])]);
          md.nodes[mid].y() = m.nodes[mid].y() + d * g;
        }
    mesh::Problem pb = sv.problem();
    if (zero_current) pb.coils[zero.coil].current = 0;
    for (const std::size_t c : coils)
      if (pb.coils[c].window) {
        pb.coils[c].window->z0 += d;
        pb.coils[c].window->z1 += d;
      }
    if (!s2) s2 = std::make_unique<solver::MagnetostaticSolver>(pb, md, so);
    else s2->update_geometry(pb);
    return s2->solve(&base).coenergy_J;
  };
  try {
    out.F_virtual = (coenergy(out.delta, sol, false) - coenergy(-out.delta, sol, false)) / (2 * out.delta);
    if (out.subtracted)
      out.F_virtual -= (coenergy(out.delta, *zero.solution, true) - coenergy(-out.delta, *zero.solution, true)) /
                       (2 * out.delta);
  } catch (const std::exception& e) {
    out.reason = fmt::format("virtual work: {}", e.what());
  }
  return out;
}

}  // namespace vca::postproc
