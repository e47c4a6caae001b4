#pragma once
// Standard multi-objective test problems with known Pareto fronts, used to validate the NSGA-II
// (tests/design, bench/). docs/validation.md, design section.
//   ZDT1-3: Zitzler, Deb, Thiele, Evol. Comput. 8(2), 2000; n = 30, x in [0, 1]^n.
//   BNH:    Binh & Korn 1997 (as in Deb, "Multi-Objective Optimization using EAs", 2001).
//   SRN:    Srinivas & Deb 1994.
#include <cstddef>
#include <vector>

#include <vca/design/nsga2.hpp>

namespace vca::design {

class Zdt : public MooProblem {
 public:
  /// @param which 1, 2 or 3; @param n number of variables (30 in the original suite)
  explicit Zdt(int which, std::size_t n = 30);
  std::size_t n_var() const override { return n_; }
  std::size_t n_obj() const override { return 2; }
  std::vector<double> lower() const override { return std::vector<double>(n_, 0.0); }
  std::vector<double> upper() const override { return std::vector<double>(n_, 1.0); }
  double evaluate(const double* x, double* f) const override;
  /// f_2 on the optimal front (g = 1) as a function of f_1 in [0, 1] (ZDT3: before removing the
  /// dominated parts).
  double front_f2(double f1) const;

 private:
  int which_;
  std::size_t n_;
};

/// BNH: min f1 = 4 x1^2 + 4 x2^2, f2 = (x1 - 5)^2 + (x2 - 5)^2, x1 in [0, 5], x2 in [0, 3],
/// s.t. (x1 - 5)^2 + x2^2 <= 25, (x1 - 8)^2 + (x2 + 3)^2 >= 7.7.
class Bnh : public MooProblem {
 public:
  std::size_t n_var() const override { return 2; }
  std::size_t n_obj() const override { return 2; }
  std::vector<double> lower() const override { return {0.0, 0.0}; }
  std::vector<double> upper() const override { return {5.0, 3.0}; }
  double evaluate(const double* x, double* f) const override;
};

/// SRN: min f1 = 2 + (x1 - 2)^2 + (x2 - 1)^2, f2 = 9 x1 - (x2 - 1)^2, x in [-20, 20]^2,
/// s.t. x1^2 + x2^2 <= 225, x1 - 3 x2 + 10 <= 0.
class Srn : public MooProblem {
 public:
  std::size_t n_var() const override { return 2; }
  std::size_t n_obj() const override { return 2; }
  std::vector<double> lower() const override { return {-20.0, -20.0}; }
  std::vector<double> upper() const override { return {20.0, 20.0}; }
  double evaluate(const double* x, double* f) const override;
};

/// Objective vectors (row-major, 2 per point) of @p samples points along each analytic piece of
/// the problem's Pareto-optimal set, filtered to the non-dominated ones. Used to compute the
/// reference hypervolume numerically; the sampled front's HV converges to the exact one from
/// below with an error O(1/samples). The pieces are derived in docs/validation.md.
std::vector<double> zdt_reference_front(int which, std::size_t samples);
std::vector<double> bnh_reference_front(std::size_t samples);
std::vector<double> srn_reference_front(std::size_t samples);

}  // namespace vca::design
