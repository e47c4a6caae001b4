#pragma once
// The paper's optimisation problem (section 2.2) as a MooProblem: variables (B_g, J, l_m, l) of
// Table 1, objectives min (r, g, r_m) by (T5.14)-(T5.16), constraints g6-g8 by (T5.19).
#include <vca/design/circuit.hpp>
#include <vca/design/model_correction.hpp>
#include <vca/design/nsga2.hpp>

namespace vca::design {

struct Interval {
  double lo = 0, hi = 0;
};

/// Table 1 ranges, SI.
struct CvcaBounds {
  Interval B_g{0.0, 2.0};      ///< [T]
  Interval J{0.0, 6.5e6};      ///< [A/m^2]
  Interval l_m{0.0, 0.9};      ///< [m]
  Interval l{0.0, 0.09};       ///< [m]
};

/// Upper limits of the objectives (r, g, r_m) [m]: the region of interest (T5.19a). The paper's
/// problem has an unbounded front (r -> infinity as g -> c+, g -> infinity as B_g -> 0), so
/// without these the population spreads over designs metres to kilometres in size.
struct ObjectiveLimits {
  double r = 50e-3, g = 50e-3, r_m = 50e-3;
};

/// The spec the circuit is evaluated with at @p v under @p c (T5.42): F = F_N / k_F(l/g), g from
/// (T5.15); @p spec itself for the identity or an undefined v.
CircuitSpec corrected_spec(const CircuitSpec& spec, const ModelCorrection& c, const DesignVariables& v);

class CvcaProblem : public MooProblem {
 public:
  /// @p correction: the space-mapping correction (T5.41, T5.43); the identity (default) is the
  /// paper's problem.
  CvcaProblem(const CircuitSpec& spec, const CvcaBounds& bounds, const ObjectiveLimits& limits = {},
              const ModelCorrection& correction = {})
      : spec_(spec), bounds_(bounds), limits_(limits), correction_(correction) {}
  std::size_t n_var() const override { return 4; }
  std::size_t n_obj() const override { return 3; }
  std::vector<double> lower() const override;
  std::vector<double> upper() const override;
  /// f = (r, g, r_m) [m]; returns the violation (T5.19) plus the region-of-interest part
  /// sum_k max(0, (f_k - f_k,max) / 1 mm) (T5.19a).
  double evaluate(const double* x, double* f) const override;
  /// g6 P/P_max - 1, g7 (r_m - r)/L0, g8 (c - g)/L0, the region of interest (f_k - f_k,max)/L0
  /// (T5.19, T5.19a); an undefined design (a variable <= 0, g <= c or r_m <= 0) gets its total
  /// violation in every entry.
  /// With a validity constraint (T5.43), a 7th: max((q_min g - l)/L0, (m_min s - l_m)/L0).
  std::size_t n_constraints() const override { return correction_.has_validity() ? 7 : 6; }
  double evaluate_constraints(const double* x, double* f, double* g) const override;

  /// x = (B_g [T], J [A/m^2], l_m [m], l [m]).
  static DesignVariables variables(const double* x) { return {x[0], x[1], x[2], x[3]}; }
  const CircuitSpec& spec() const { return spec_; }
  const CvcaBounds& bounds() const { return bounds_; }
  const ObjectiveLimits& limits() const { return limits_; }

 private:
  CircuitSpec spec_;
  CvcaBounds bounds_;
  ObjectiveLimits limits_;
  ModelCorrection correction_;
};

}  // namespace vca::design
