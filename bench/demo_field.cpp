#include "demo_field.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

#include <boost/math/quadrature/gauss.hpp>

#include <vca/common/constants.hpp>
#include <vca/common/parallel.hpp>
#include <vca/mesh/cvca.hpp>
#include <vca/render/plot.hpp>

namespace vca::demo {

using common::constants::mu0;
constexpr double pi = std::numbers::pi;

double cel(double kc, double p, double c, double s) {
  if (kc == 0) return std::numeric_limits<double>::infinity();
  constexpr double errtol = 1e-13;
  double k = std::abs(kc), pp = p, cc = c, ss = s, em = 1.0;
  if (p > 0) {
    pp = std::sqrt(p);
    ss = s / pp;
  } else {
    double f = kc * kc;
    double q = 1.0 - f;
    const double g = 1.0 - pp;
    f -= pp;
    q *= ss - c * pp;
    pp = std::sqrt(f / g);
    cc = (c - ss) / g;
    ss = -q / (g * g * pp) + cc * pp;
  }
  double f = cc;
  cc += ss / pp;
  double g = k / pp;
  ss = 2 * (ss + f * g);
  pp += g;
  g = em;
  em += k;
  double kk = k;
  while (std::abs(g - k) > g * errtol) {
    k = 2 * std::sqrt(kk);
    kk = k * em;
    f = cc;
    cc += ss / pp;
    g = kk / pp;
    ss = 2 * (ss + f * g);
    pp += g;
    g = em;
    em += k;
  }
  return 0.5 * pi * (ss + cc * em) / (em * (em + pp));
}

// With kc^2 = 1 - k^2 = ((a - r)^2 + z^2) / ((a + r)^2 + z^2) (no cancellation near the loop)
// and, cel being linear in (c, s): (1 - k^2/2) K - E = (k^2 / 2) cel(kc, 1, -1, 1), so
//   A = mu0 k / (2 pi) sqrt(a / r) cel(kc, 1, -1, 1).
double loop_A(double a, double r, double z) {
  if (r <= 0) return 0.0;
  const double den = (a + r) * (a + r) + z * z;
  const double k2 = 4 * a * r / den;
  if (k2 < 1e-4) {
    // (1 - k^2/2) K - E = (pi/32) k^4 (1 + 3 k^2 / 4 + O(k^4)) (series of K and E).
    return mu0 * std::sqrt(k2) * k2 * std::sqrt(a / r) / 32.0 * (1 + 0.75 * k2);
  }
  const double kc = std::sqrt(((a - r) * (a - r) + z * z) / den);
  return mu0 * std::sqrt(k2) / (2 * pi) * std::sqrt(a / r) * cel(kc, 1, -1, 1);
}

// The loop integrand peaks (logarithmically, if r = a) at z' = clamp(z, z1, z2). Each side of
// that point gets a 30-point Gauss-Legendre rule in u with z' = z_c +- L u^2 (dz' = 2 L u du),
// which turns the log peak into the integrable u ln u.
double SheetSolenoid::psi(double r, double z) const {
  if (r <= 0) return 0.0;
  using GL = boost::math::quadrature::gauss<double, 30>;
  const double zc = std::clamp(z, z1, z2);
  double A = 0;
  for (const auto& [L, sgn] : {std::pair{z2 - zc, 1.0}, std::pair{zc - z1, -1.0}}) {
    if (L <= 0) continue;
    A += GL::integrate([&](double u) { return loop_A(a, r, z - (zc + sgn * L * u * u)) * 2 * L * u; }, 0.0, 1.0);
  }
  return r * K * A;
}

Eigen::Vector2d SheetSolenoid::B(double r, double z) const {
  const double B0 = mu0 * K / pi;
  const double b = 0.5 * (z2 - z1), zeta = z - 0.5 * (z1 + z2);
  const double gamma = (a - r) / (a + r);
  double Br = 0, Bz = 0;
  for (int sgn : {+1, -1}) {
    const double zs = zeta + sgn * b;
    const double d = std::sqrt(zs * zs + (r + a) * (r + a));
    const double alpha = a / d, beta = zs / d;
    double kc = std::sqrt((zs * zs + (a - r) * (a - r)) / (zs * zs + (a + r) * (a + r)));
    if (kc == 0) kc = 1e-12;  // on the rim itself: the field is log-singular there
    Br += sgn * alpha * cel(kc, 1, 1, -1);
    Bz += sgn * beta * cel(kc, gamma * gamma, 1, gamma);
  }
  return {B0 * Br, B0 * a / (a + r) * Bz};
}

mesh::TriMesh tensor_mesh(const std::vector<double>& r, const std::vector<double>& z) {
  mesh::TriMesh m = mesh::tensor_product_mesh(r, z, "air", "air");
  m.regions[0].kind = mesh::RegionKind::Background;
  return m;
}

namespace {

// Grid lines through every breakpoint, intervals cut into equal cells of at most h(mid).
template <class H>
std::vector<double> grid_lines(std::vector<double> breaks, H h_of) {
  std::sort(breaks.begin(), breaks.end());
  breaks.erase(std::unique(breaks.begin(), breaks.end(), [](double u, double v) { return std::abs(u - v) < 1e-12; }),
               breaks.end());
  std::vector<double> out{breaks.front()};
  for (std::size_t i = 0; i + 1 < breaks.size(); ++i) {
    const double len = breaks[i + 1] - breaks[i];
    const int n = std::max(1, static_cast<int>(std::ceil(len / h_of(0.5 * (breaks[i] + breaks[i + 1])) - 1e-9)));
    for (int k = 1; k <= n; ++k) out.push_back(breaks[i] + len * k / n);
  }
  return out;
}

}  // namespace

DemoCase cvca_demo(double h, double x) {
  mesh::CvcaParams p;  // the paper's design (cases/paper_cvca.md)
  const mesh::Problem pb = mesh::build_cvca(p, x);
  const double RA = p.R_A(), LA = p.L_A();
  const mesh::Box coil = p.coil_box(x);
  // Domain: the actuator plus air around it; cells h inside [0, R_A + 2h] x [-2h, top + 2h],
  // growing to 3h further out.
  const double r_out = RA + 22e-3, z_lo = -24e-3, z_hi = std::max(LA, coil.z1) + 24e-3;
  std::vector<double> rb = {0, r_out, RA + 2 * h}, zb = {z_lo, z_hi, -2 * h, std::max(LA, coil.z1) + 2 * h};
  for (const auto& reg : pb.regions) {
    const mesh::Box b = reg.boundary.bounding_box();
    rb.insert(rb.end(), {b.r0, b.r1});
    zb.insert(zb.end(), {b.z0, b.z1});
  }
  const double r_in_max = RA + 2 * h, z_in_min = -2 * h, z_in_max = std::max(LA, coil.z1) + 2 * h;
  const auto rs = grid_lines(rb, [&](double r) { return r < r_in_max ? h : 3 * h; });
  const auto zs = grid_lines(zb, [&](double z) { return z > z_in_min && z < z_in_max ? h : 3 * h; });
  DemoCase d;
  d.mesh = tensor_mesh(rs, zs);
  // Regions by centroid: the Problem's regions (Normal), the rest air.
  d.mesh.regions.clear();
  for (const auto& reg : pb.regions) d.mesh.regions.push_back({reg.name, reg.material, mesh::RegionKind::Normal});
  const int air = static_cast<int>(d.mesh.regions.size());
  d.mesh.regions.push_back({"air", "air", mesh::RegionKind::Background});
  for (std::size_t t = 0; t < d.mesh.num_triangles(); ++t) {
    const mesh::Point c = d.mesh.centroid(t);
    d.mesh.tri_region[t] = air;
    for (std::size_t r = 0; r < pb.regions.size(); ++r)
      if (pb.regions[r].boundary.contains(c)) d.mesh.tri_region[t] = static_cast<int>(r);
  }
  mesh::make_order2(d.mesh);

  const auto sources = cvca_sources(p, x, 0.25 * h);
  sample_field(sources, d.mesh, d.psi, d.B);
  d.current = p.current();
  d.saturation.assign(d.mesh.regions.size(), {});
  for (std::size_t r = 0; r < pb.regions.size(); ++r)
    if (pb.regions[r].material == p.core_material) d.saturation[r] = {true, 1.5};
  d.title = render::plot_title("paper_cvca (demo: analytic air-core field)", x, d.current);
  return d;
}

std::vector<SheetSolenoid> cvca_sources(const mesh::CvcaParams& p, double x, double inset) {
  const double Br = 1.3;
  const double zm0 = p.x1 + p.x3, zm1 = zm0 + p.l_m;
  std::vector<SheetSolenoid> sheets;
  sheets.push_back({p.r_m - inset, zm0, zm1, Br / mu0});
  const mesh::Box coil = p.coil_box(x);
  const double NI = p.N * p.current();
  for (int k = 0; k < 4; ++k)
    sheets.push_back({coil.r0 + (k + 0.5) * (coil.r1 - coil.r0) / 4, coil.z0, coil.z1, NI / 4 / (coil.z1 - coil.z0)});
  return sheets;
}

void sample_field(const std::vector<SheetSolenoid>& sources, const mesh::TriMesh& mesh, std::vector<double>& psi,
                  std::vector<double>& B) {
  const std::size_t n = mesh.nodes.size();
  psi.assign(n, 0.0);
  B.assign(n, 0.0);
  vca::common::parallel_for(n, [&](std::size_t i) {
    const double r = mesh.nodes[i].x(), z = mesh.nodes[i].y();
    double ps = 0;
    Eigen::Vector2d b = Eigen::Vector2d::Zero();
    for (const auto& s : sources) {
      ps += s.psi(r, z);
      b += s.B(r, z);
    }
    psi[i] = ps;
    B[i] = b.norm();
  });
}

DemoCase cvca_demo_on(mesh::TriMesh mesh, const mesh::CvcaParams& p, double x, const std::string& iron_material,
                      const std::string& case_name) {
  DemoCase d;
  d.mesh = std::move(mesh);
  if (d.mesh.order != 2) mesh::make_order2(d.mesh);
  sample_field(cvca_sources(p, x, 0.25e-3), d.mesh, d.psi, d.B);
  d.current = p.current();
  d.saturation.assign(d.mesh.regions.size(), {});
  for (std::size_t r = 0; r < d.mesh.regions.size(); ++r)
    if (d.mesh.regions[r].material == iron_material) d.saturation[r] = {true, 1.5};
  d.title = render::plot_title(case_name + " (demo: analytic air-core field)", x, d.current);
  return d;
}

}  // namespace vca::demo
