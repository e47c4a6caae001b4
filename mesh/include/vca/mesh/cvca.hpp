#pragma once
// Parametric geometry of the cylindrical voice-coil actuator (paper Fig. 2 and Fig. 5), exactly as
// ../shared/cases/paper_cvca.md reconstructs it. All lengths SI [m].
#include <vca/mesh/problem.hpp>

namespace vca::mesh {

struct CvcaParams {
  double r = 15e-3;     ///< core radius (pole piece and lower yoke)
  double g = 5e-3;      ///< radial air gap between pole piece and outer shell
  double r_m = 15e-3;   ///< magnet radius, 0 < r_m <= r
  double l_m = 60e-3;   ///< magnet length (axial)
  double l = 6e-3;      ///< pole-piece thickness
  double c = 2e-3;      ///< total radial clearance of the coil in the gap
  double c_in = 1e-3;   ///< inner clearance (default c/2); c_out = c - c_in
  double s = 65e-3;     ///< stroke
  double N = 710;       ///< turns
  double J = 6e6;       ///< gross current density [A/m^2] (used if I is not given)
  double I = 0;         ///< current per turn [A]; if nonzero it overrides J
  bool current_given = false;
  double x1 = 6e-3;     ///< bottom plate thickness
  double x2 = 5e-3;     ///< outer shell radial thickness
  double x3 = 6e-3;     ///< lower yoke height
  double x = 0;         ///< coil position, 0 <= x <= s
  double direction = 1.5707963267948966;  ///< magnetisation angle [rad] (+z)
  std::string core_material = "steel_1010";
  std::string magnet_material = "ndfeb_n42";
  std::string coil_material = "copper";
  double coil_sign = +1;  ///< +1: current along +phi

  // Derived dimensions (paper_cvca.md, "Derived").
  double R_A() const { return r + g + x2; }          ///< outer radius
  double L_A() const { return x1 + x3 + l_m + l; }   ///< total height
  double L_c() const { return l + s; }               ///< coil length
  double c_out() const { return c - c_in; }
  double coil_r0() const { return r + c_in; }
  double coil_r1() const { return r + g - c_out(); }
  double coil_area() const { return (g - c) * L_c(); }
  /// Coil cross-section at position x.
  Box coil_box(double x_pos) const { return {coil_r0(), coil_r1(), L_A() - L_c() + x_pos, L_A() + x_pos}; }
  /// The band the coil sweeps over the whole stroke [0, s].
  Box coil_band() const { return {coil_r0(), coil_r1(), L_A() - L_c(), L_A() + s}; }
  /// Current per turn [A]: I if given, else J (g - c)(l + s) / N (paper eq. 11).
  double current() const { return current_given ? I : J * coil_area() / N; }

  /// Throws InputError (file, key) when the parameters cannot make an actuator.
  void validate(const std::string& file) const;
};

enum class CoilModel {
  Conforming,  ///< the coil is a region of its own at position x (exact geometry)
  Band,        ///< the coil's travel band is one air region; the coil is a window in it
};

/// The one check of a coil position: @p x [m] must be a finite number in the stroke [0, @p s]
/// (1e-12 relative slack at the ends). Throws InputError(file, key) otherwise; the reason names
/// the position in mm and the stroke. Used for [cvca] x_mm, [sweep] positions, run_sweep() and
/// `--x` on the command line (through Model::check_position).
void check_in_stroke(double x, double s, const std::string& file, const std::string& key);

/// Regions, coil and magnet of the CVCA at coil position @p x [m] (materials not included).
Problem build_cvca(const CvcaParams& p, double x, CoilModel model = CoilModel::Conforming);

}  // namespace vca::mesh
