#pragma once
// Constitutive laws per mesh region, built from the Problem's MaterialSpec data.
// docs/theory.md (T2.3), (T2.5)-(T2.7), (T2.17).
//
//   Linear:     H = nu B,  nu = 1 / (mu0 mu_r)                   w = nu |B|^2 / 2
//   Nonlinear:  H = nu(|B|^2) B (BHCurve)                        w = int_0^|B| H db
//   Magnet:     B = mu0 mu_r H + Br d  =>  H = nu_m (B - Br d)  w = nu_m |B|^2 / 2 - nu_m Br d.B
//   Shell:      H = N(r, z) B, N the shell-map tensor (T2.17)   w = B.N B / 2
// In every case H = dw/dB and the tangent D = dH/dB is symmetric positive definite.
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <vca/mesh/problem.hpp>
#include <vca/mesh/tri_mesh.hpp>
#include <vca/solver/bh_curve.hpp>
#include <vca/solver/shell_map.hpp>

namespace vca::solver {

enum class LawKind { Linear, Nonlinear, Magnet, Shell };

struct MaterialLaw {
  LawKind kind = LawKind::Linear;
  std::string material;                  ///< material name (Problem::materials key)
  double nu = 0;                         ///< Linear / Magnet / Shell base reluctivity [m/H]
  std::shared_ptr<const BHCurve> curve;  ///< Nonlinear
  Eigen::Vector2d Br{0, 0};              ///< Magnet: remanence vector Br d in (r, z) [T]
  ShellMap shell;                        ///< Shell: the mapping
  bool iron = false;                     ///< counts for B_max_iron (MaterialSpec::is_iron)
  bool linear() const { return kind != LawKind::Nonlinear; }
};

/// Energy density, field and tangent at one point.
struct Constitutive {
  double w = 0;          ///< energy density [J/m^3]
  Eigen::Vector2d H;     ///< dw/dB [A/m]
  Eigen::Matrix2d D;     ///< dH/dB [m/H]
  double nu_secant = 0;  ///< |H| / |B| for isotropic laws (nu at B = 0), for reporting mu_r
};

/// Evaluate @p law at flux density @p B [T] at the point (r, z) [m] (r, z only used by Shell).
Constitutive evaluate(const MaterialLaw& law, const Eigen::Vector2d& B, double r, double z);

/// One law per mesh region (TriMesh::regions order). Throws InputError naming @p file when a
/// region's material is missing from the problem or a magnet region has no direction.
std::vector<MaterialLaw> build_material_laws(const mesh::Problem& problem, const mesh::TriMesh& mesh,
                                             const std::string& file = "");

}  // namespace vca::solver
