#pragma once
// The actuator's flux-linkage and force maps psi(x, i), F(x, i) from an FEA sweep over positions
// and currents (maps.csv of `vca sweep --currents ...`), as one co-energy surface.
//                                                           docs/theory.md (T6.25)-(T6.28)
//
//   W(x, i) = W'(x, i) - W'(x, 0)   [J]   the coil's co-energy (magnet-only part removed)
//   psi(x, i) = dW/di  [Wb],   F(x, i) = dW/dx  [N],   L_inc(x, i) = d2W/di2  [H]
//
// W is a tensor-product quintic Hermite surface on the (x, i) grid. In i: at every node the
// FEA's W', psi = dW'/di and L_inc = d2W'/di2 (exact data of the solve). In x: the FEA's
// F = dW'/dx as the x-slope of W, and as x-slopes of psi and L_inc their estimates dF/di and
// d2F/di2 by three-point differences of F along i (T3.6; exact where F is quadratic in i, i.e. in
// a linear magnetic circuit; at i = 0 the exact k_B of (T3.8) when the column is there); the
// x-curvatures dF/dx, d2F/dxdi, d3F/dxdi2 by three-point differences along x. psi and F are then
// the exact derivatives of one potential, so the time-domain model with psi as its state and F
// as its force conserves energy by construction, and at the nodes psi, F and L_inc equal the
// FEA's. Smoothness: W is C^2, so psi and F are C^1 in x and in i (no force kinks at the map's
// positions for the integrator to step over). psi increases with i (d2W/di2 > 0, checked on a
// 9 x 9 lattice in every cell), which the inverse i(x, psi) relies on. Outside the grid the
// surface is continued: linearly in x (F held), quadratically in i (psi linear in i with the
// end's L_inc, C^1).
#include <array>
#include <cstddef>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

namespace vca::dynamics {

/// W and its partial derivatives at one point (x [m], i [A]); suffixes name the derivatives.
struct MapPoint {
  double W = 0;     ///< co-energy [J]
  double Wx = 0;    ///< F [N]
  double Wi = 0;    ///< psi [Wb]
  double Wxx = 0;   ///< dF/dx [N/m]
  double Wxi = 0;   ///< dF/di = dpsi/dx [N/A]
  double Wii = 0;   ///< L_inc [H]
  double Wxxi = 0;  ///< [N/(A m)]
  double Wxii = 0;  ///< dL_inc/dx [H/m]
  bool outside = false;  ///< (x, i) outside the grid (the continuation was used)
};

class FluxMap {
 public:
  /// Nodal data on the grid x (strictly increasing, >= 2) x I (strictly increasing, >= 2),
  /// row-major by position: value[j * I.size() + k] at (x[j], I[k]). SI.
  /// @param W co-energy relative to i = 0 [J]; @param psi flux linkage [Wb]; @param L_inc
  /// dpsi/di [H]; @param F force [N]; @param F_i dF/di [N/A]; @param F_ii d2F/di2 [N/A^2];
  /// @param F_x dF/dx [N/m]; @param F_xi d2F/dxdi [N/(A m)]; @param F_xii d3F/dxdi2 [N/(A^2 m)].
  /// Throws InputError (naming @p source) when psi does not increase with i somewhere.
  struct Nodes {
    std::vector<double> W, psi, L_inc, F, F_i, F_ii, F_x, F_xi, F_xii;
  };
  FluxMap(std::string source, std::vector<double> x, std::vector<double> I, const Nodes& nodes);

  /// W and its derivatives at (x, i).
  MapPoint at(double x, double i) const;

  /// W(x, .) at one position: per current interval k the polynomial in t = (i - I_k)/(I_k+1 - I_k)
  /// (degree 5, monomial coefficients), with the x-continuation outside the grid applied.
  struct Slice {
    double x = std::numeric_limits<double>::quiet_NaN();
    std::vector<std::array<double, 6>> poly;
  };
  Slice slice(double x) const;
  void slice(double x, Slice& s) const;  ///< the same into @p s (its storage reused)
  /// The current i with psi(x, i) = @p psi [A] on slice @p s of x: psi is increasing in i, so the
  /// root is unique: the interval from the nodal psi(x, I_k) (binary search), then Newton's method
  /// on its polynomial kept inside the bracket; beyond the end currents psi is linear in i (the
  /// continuation of at()), solved directly. A function of (x, psi) only (no warm start), so the
  /// model's right-hand side is one too.
  double current(const Slice& s, double psi) const;
  double current(double x, double psi) const;

  const std::string& source() const { return source_; }
  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& currents() const { return I_; }
  double x_lo() const { return x_.front(); }
  double x_hi() const { return x_.back(); }
  double i_lo() const { return I_.front(); }
  double i_hi() const { return I_.back(); }

 private:
  // One cell's W as sum_m sum_n C[m][n] s^m t^n, s = (x - x_j)/hx, t = (i - I_k)/hi (row-major,
  // 6 x 6), built from the corner data by the Hermite basis.
  using Cell = std::array<double, 36>;
  std::size_t cell_x(double x) const;
  std::size_t cell_i(double i) const;
  /// Derivative table T[p][q] = d^p/dx^p d^q/di^q W at (x, i) inside cell (jx, ki), p <= 2, q <= 3.
  void table(std::size_t jx, std::size_t ki, double x, double i, double T[3][4]) const;
  double psi_node(const Slice& s, std::size_t k) const;
  void check_monotone() const;

  std::string source_;
  std::vector<double> x_, I_;
  std::vector<Cell> cells_;  // (x_.size() - 1) * (I_.size() - 1), row-major by x cell
};

/// True when @p file's header has the map's columns (x_mm, I_A, psi_Wb, F_N, coenergy_J).
bool is_flux_map_csv(const std::filesystem::path& file);

/// Read maps.csv (docs/case-format.md, "maps.csv"): the full grid of positions x currents, any
/// row order, each pair once, 0 A among the currents; columns x_mm, I_A, psi_Wb, F_N, coenergy_J,
/// L_inc_mH and optionally kB_exact_Vs_per_m, status (non-zero: refused). Errors name the file,
/// the column and the line.
FluxMap read_flux_map(const std::filesystem::path& file);

}  // namespace vca::dynamics
