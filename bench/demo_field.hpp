#pragma once
// Analytic demo field for the renderer while the solver is being written (issue 5): the
// air-core field of the paper CVCA's magnet and coil, each an ideal solenoid current sheet, on a
// tensor-product mesh of the paper geometry. NOT the actuator's field (no iron): a realistic,
// smooth, exactly known field to look at and to time the renderer with.
#include <string>
#include <vector>

#include <Eigen/Core>

#include <vca/mesh/cvca.hpp>
#include <vca/mesh/tri_mesh.hpp>
#include <vca/render/plot.hpp>

namespace vca::demo {

/// Bulirsch's complete elliptic integral
///   cel(kc, p, c, s) = int_0^{pi/2} (c cos^2 t + s sin^2 t) / ((cos^2 t + p sin^2 t) sqrt(cos^2 t + kc^2 sin^2 t)) dt
/// (R. Bulirsch, Numer. Math. 13 (1969) 305; the algorithm as given by N. Derby and S. Olbert,
/// Am. J. Phys. 78 (2010) 229, appendix). kc != 0.
double cel(double kc, double p, double c, double s);

/// A_phi [Wb/m] at (r, z) of a circular loop of radius a [m] in the plane z = 0 carrying 1 A:
///   A = mu0 / (pi k) sqrt(a / r) [(1 - k^2/2) K(k) - E(k)],  k^2 = 4 a r / ((a + r)^2 + z^2)
/// (J. D. Jackson, Classical Electrodynamics, 3rd ed., eq. 5.37), series for small k.
double loop_A(double a, double r, double z);

/// An ideal solenoid: a current sheet at radius a [m], z in [z1, z2] [m], surface current
/// density K [A/m] along +phi (N I / length).
struct SheetSolenoid {
  double a = 0, z1 = 0, z2 = 0, K = 0;
  /// psi = r A_phi [Wb/rad]: r K int_{z1}^{z2} A_loop(a, r, z - z') dz' (graded Gauss-Legendre
  /// on both sides of z' = clamp(z, z1, z2), where the integrand has its logarithmic peak).
  double psi(double r, double z) const;
  /// (B_r, B_z) [T], closed form of Derby & Olbert (2010), eqs. for the ideal solenoid.
  Eigen::Vector2d B(double r, double z) const;
};

/// Tensor-product triangle mesh on the grid lines @p r x @p z [m] (ascending), cells cut along
/// alternating diagonals, one region "air" (Background).
mesh::TriMesh tensor_mesh(const std::vector<double>& r, const std::vector<double>& z);

struct DemoCase {
  mesh::TriMesh mesh;                              ///< order 2
  std::vector<double> psi, B;                      ///< nodal r A_phi [Wb/rad], |B| [T]
  std::vector<render::RegionSaturation> saturation;  ///< steel regions iron, knee 1.5 T
  std::string title;
  double current = 0;  ///< coil current per turn [A]
};

/// Sources of the CVCA @p p at coil position @p x [m]: the magnet as the sheet K = Br / mu0
/// (Br = 1.3 T, N42) at r = r_m - inset (an axially magnetised cylinder of mu_r ~ 1 is
/// equivalent to that surface current; the inset keeps mesh nodes off its singular rim), the
/// coil as 4 sheets across its thickness carrying N I.
std::vector<SheetSolenoid> cvca_sources(const mesh::CvcaParams& p, double x, double inset);

/// psi and |B| of @p sources at every node of @p mesh (2 threads, vca::parallel_for).
void sample_field(const std::vector<SheetSolenoid>& sources, const mesh::TriMesh& mesh,
                  std::vector<double>& psi, std::vector<double>& B);

/// The paper CVCA (cases/paper_cvca.md) at coil position @p x [m] on a tensor-product mesh:
/// regions from mesh::build_cvca, grid lines on every region edge, cells <= h [m] in and
/// around the actuator (coarser outside), sources inset by h/4.
DemoCase cvca_demo(double h, double x);

/// The same field on a given mesh of the CVCA (e.g. generate_mesh of cases/paper_cvca.toml),
/// sources inset by 0.25 mm; iron = regions whose material is @p iron_material (knee 1.5 T).
DemoCase cvca_demo_on(mesh::TriMesh mesh, const mesh::CvcaParams& p, double x, const std::string& iron_material,
                      const std::string& case_name);

}  // namespace vca::demo
