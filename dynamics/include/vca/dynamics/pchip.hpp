#pragma once
// Shape-preserving piecewise cubic Hermite interpolation (PCHIP, Fritsch & Carlson 1980,
// SIAM J. Numer. Anal. 17(2) 238-246; the end slopes as in Moler, "Numerical Computing with
// MATLAB", section 3.4).                                                  docs/theory.md (T6.1)
//
// Why PCHIP for the FEA tables K(x), L(x): the curve is C^1 (the integrator sees a continuous
// right-hand side and a continuous Jacobian, so no step rejections at every table node, which a
// piecewise-linear table would cause), it never overshoots between points (a monotone run of
// FEA values stays monotone: no spurious force bumps that a natural cubic spline would add near
// the stroke ends), and its derivative dL/dx (needed by the energy-consistent EMF) exists
// everywhere. Outside [x_0, x_n] the end value is held (the end stops keep x inside anyway).
#include <cstddef>
#include <vector>

namespace vca::dynamics {

class Pchip {
 public:
  Pchip() = default;
  /// @param x strictly increasing abscissae (at least 2)
  /// @param y values at @p x
  Pchip(std::vector<double> x, std::vector<double> y);

  double operator()(double x) const;
  /// Value and first derivative at @p x.
  void eval(double x, double& y, double& dydx) const;
  /// Value, first and second derivative (the second is piecewise linear, discontinuous at nodes).
  void eval2(double x, double& y, double& dydx, double& d2ydx2) const;
  /// eval() of two interpolants on the same nodes (a.x() == b.x(), the caller's precondition)
  /// with one interval search and one set of basis functions; bit-identical to two eval() calls.
  /// @p hint: the interval of the previous call (updated; consecutive calls are close, so the
  /// search is usually two comparisons; the interval found is the same either way).
  static void eval_pair(const Pchip& a, const Pchip& b, double x, double& ya, double& da,
                        double& yb, double& db, std::size_t& hint);
  double derivative(double x) const;
  double min_value() const;
  double max_value() const;
  bool empty() const { return x_.empty(); }
  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& y() const { return y_; }

 private:
  std::size_t interval(double x) const;
  std::vector<double> x_, y_, d_;  // nodes, values, node slopes
  double uniform_dx_ = 0;          // > 0 if the nodes are equally spaced (O(1) look-up)
};

}  // namespace vca::dynamics
