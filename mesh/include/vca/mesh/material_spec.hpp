#pragma once
// Material descriptions as data (the solver turns them into reluctivity laws).
#include <string>
#include <vector>

namespace vca::mesh {

enum class MaterialKind {
  Linear,           ///< constant relative permeability mu_r
  Nonlinear,        ///< isotropic B-H curve (soft iron)
  PermanentMagnet,  ///< linear demagnetisation line B = mu0 mu_r H + Br (along the magnetisation)
};

struct MaterialSpec {
  std::string name;
  MaterialKind kind = MaterialKind::Linear;
  std::string source;            ///< where the data comes from (datasheet, FEMM library, ...)
  double mu_r = 1.0;             ///< linear mu_r, or recoil permeability of a magnet [-]
  std::vector<double> bh_H;      ///< B-H table, H [A/m], starts at 0, strictly increasing
  std::vector<double> bh_B;      ///< B-H table, B [T], starts at 0, strictly increasing
  double Br = 0.0;               ///< remanence [T] (magnets)
  double B_knee = 1.5;           ///< saturation knee [T] for the verdict (iron)
  double H_knee = 0.0;           ///< demagnetisation knee field [A/m], negative (magnets; 0 = none)
  double resistivity = 0.0;      ///< [ohm m] (conductors; 0 = not a conductor)
  double alpha_R = 0.0;          ///< temperature coefficient of resistance [1/K]
  double density = 0.0;          ///< [kg/m^3] (0 = unknown)

  bool is_magnetic() const { return kind == MaterialKind::Nonlinear || mu_r > 1.0 + 1e-9; }
  bool is_iron() const { return kind == MaterialKind::Nonlinear || (kind == MaterialKind::Linear && mu_r > 10.0); }
};

/// Check a B-H table: >= 5 points, starting at (0, 0), H and B strictly increasing, finite.
/// Throws InputError naming @p file and @p key.
void validate_bh_table(const std::vector<double>& H, const std::vector<double>& B,
                       const std::string& file, const std::string& key, int line);

}  // namespace vca::mesh
