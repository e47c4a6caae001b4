#pragma once
// Smooth monotone B-H law of a soft magnetic material, built from a measured table.
// docs/theory.md (T2.5)-(T2.7).
//
//   H(B): monotone piecewise-cubic Hermite interpolant of the table (Fritsch-Carlson /
//         Brodlie derivatives), with H''(0) = 0 so that H is odd and C2 at B = 0;
//         past the last point B_n: H = H_n + (B - B_n) / mu0 (slope dB/dH = mu0).   (T2.5)
//   nu(b2) = H(B) / B with B = sqrt(b2), b2 = |B|^2 [T^2]                          (T2.6)
//   dnu/db2 = (H'(B) - nu) / (2 b2);  on the first interval H = m0 B + c3 B^3, so
//         nu = m0 + c3 b2 exactly (no 0/0 at B = 0)
//   w(b2) = 1/2 int_0^b2 nu(s) ds = int_0^B H(b) db [J/m^3], exact (piecewise quartic)  (T2.7)
// H' > 0 and H/B > 0 everywhere, so the Newton Jacobian is SPD (T2.14).
#include <vector>

namespace vca::solver {

/// Reluctivity and energy at one value of b2 = |B|^2.
struct ReluctivityEval {
  double nu = 0;       ///< H/B [m/H]
  double dnu_db2 = 0;  ///< d nu / d(|B|^2) [m/(H T^2)]
  double w = 0;        ///< energy density int_0^B H db [J/m^3]
};

class BHCurve {
 public:
  /// @param H table H [A/m], starts at 0, strictly increasing (mesh::validate_bh_table)
  /// @param B table B [T], starts at 0, strictly increasing
  /// Throws std::invalid_argument if the table is not valid.
  BHCurve(std::vector<double> H, std::vector<double> B);

  double H(double B) const;       ///< [A/m], B >= 0 [T]
  double dH_dB(double B) const;   ///< [A/(m T)]
  double energy(double B) const;  ///< int_0^B H db [J/m^3]
  ReluctivityEval eval(double b2) const;

  const std::vector<double>& table_B() const { return B_; }
  const std::vector<double>& table_H() const { return H_; }
  /// Slope used at the last table point (1/mu0 unless the table forbids it, see .cpp) [A/(m T)].
  double end_slope() const { return m_.back(); }

  /// H = a + b t + c t^2 + d t^3 on [B_k, B_k+1], t = B - B_k.
  struct Cubic {
    double a, b, c, d;
  };

 private:
  int interval(double B) const;  ///< k with B_k <= B < B_{k+1}; n-1 past the end
  std::vector<double> H_, B_, m_;  ///< table and knot derivatives dH/dB
  std::vector<double> W_;          ///< int_0^{B_k} H db at the knots
  std::vector<Cubic> coef_;        ///< one cubic per interval
};

}  // namespace vca::solver
