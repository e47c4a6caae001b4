#pragma once
// Space-mapping correction of the analytic circuit (docs/theory.md 5.9, (T5.41)-(T5.43)): the
// ideal circuit (5.1) has no leakage and no fringing, so the FEA force of a built design is a
// fraction k_F of the circuit's. The fraction is fitted as a function of the pole-to-gap ratio
// q = l / g, the ratio that decides how much of the magnet's flux fringes past the pole instead
// of crossing the coil:
//
//   k_F(q) = a0 + a1 ln q,   k_B(q) = b0 + b1 ln q                                    (T5.41)
//
// k_F = min_x F_FEA(x) / F_circuit (the force over the whole stroke against the circuit's, at
// the same geometry and current), k_B = B_g,FEA / B_g,circuit (the gap flux density mid-pole).
// The corrected model asks the circuit for F_N / k_F(q) so that the FEA gives F_N; k_B is
// reported (the force factor already contains it). Identity (a0 = 1, a1 = 0) leaves every
// result of the uncorrected model bit for bit.
//
// Validity (T5.43): the circuit assumes that the gap flux crosses a band of height l at one
// density B_g; fringing spreads it over about g beyond each pole face, so the assumption needs
// l large against g. l >= q_min g is added as a constraint when q_min > 0.
#include <cstddef>
#include <vector>

namespace vca::design {

struct ModelCorrection {
  double a0 = 1, a1 = 0;  ///< k_F(q) = a0 + a1 ln q (T5.41)
  double b0 = 1, b1 = 0;  ///< k_B(q) = b0 + b1 ln q (reported)
  /// Validity of the circuit (T5.43): l >= q_min g; 0 = no constraint.
  double q_min = 0;
  /// k_F is not taken below this (a fit extrapolated into force reversal would ask for an
  /// infinite or negative force).
  double k_floor = 0.05;
  bool identity() const { return a0 == 1 && a1 == 0 && q_min == 0; }
  /// k_F at l, g [m], clamped to >= k_floor.
  double force_factor(double l, double g) const;
  double gap_factor(double l, double g) const;
};

/// One verified design: its ratio q = l/g and the measured factors.
struct CorrectionSample {
  double l = 0, g = 0;   ///< [m]
  double k_F = 0;        ///< min_x F_FEA / F_circuit
  double k_B = 0;        ///< B_g,FEA / B_g,circuit (NaN when not measured)
};

/// (T5.42) Fit (T5.41) to @p samples (at least one): the slope a1 by least squares over all
/// samples (0 when their ln q spread is below 0.05: one ratio cannot give a slope), then a0 so
/// that the fit passes through the LAST sample exactly (the design being refined: zeroth-order
/// output space mapping, so a design that does not move is corrected to its measured factor).
/// b0, b1 likewise from the samples with a finite k_B. @p q_min is copied.
ModelCorrection fit_correction(const std::vector<CorrectionSample>& samples, double q_min);

}  // namespace vca::design
