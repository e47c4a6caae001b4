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
// density B_g (fringing spreads it over about g beyond each pole face: l >= q_min g), and it has
// no reluctance force (1/2) I^2 dL/dx: the coil of length l + s must travel beside the magnet
// (mu_r ~ 1), not beside a long iron yoke, or L(x) and with it the force change along the stroke
// (l_m >= m_min s). Both are constraints when positive.
#include <cstddef>
#include <vector>

namespace vca::design {

struct ModelCorrection {
  double a0 = 1, a1 = 0;  ///< k_F(q) = a0 + a1 ln q (T5.41)
  double b0 = 1, b1 = 0;  ///< k_B(q) = b0 + b1 ln q (reported)
  /// Validity of the circuit (T5.43): l >= q_min g; 0 = no constraint.
  double q_min = 0;
  /// Validity of the circuit (T5.43): l_m >= m_min s (the magnet beside the coil's travel, not a
  /// long iron yoke: the circuit has no reluctance force); 0 = no constraint.
  double m_min = 0;
  bool has_validity() const { return q_min > 0 || m_min > 0; }
  /// k_F is kept in [k_floor, k_ceiling]: a fit extrapolated towards force reversal would ask
  /// the circuit for an unbounded force, and the ideal circuit (no leakage, (T5.4) at the gap's
  /// mean radius, theory 5.3 item 5) overestimates the force, so k_F > 1 is an extrapolation.
  double k_floor = 0.2, k_ceiling = 1.0;
  bool identity() const { return a0 == 1 && a1 == 0 && !has_validity(); }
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

/// (T5.42) Fit (T5.41) to the samples with k_F > 0 (a design whose force reverses is outside the
/// circuit's validity, T5.43, and raises q_min instead; at least one positive sample): the slope a1 by least squares over all
/// samples (0 when their ln q spread is below 0.05: one ratio cannot give a slope), then a0 so
/// that the fit passes through the LAST sample exactly (the design being refined: zeroth-order
/// output space mapping, so a design that does not move is corrected to its measured factor).
/// b0, b1 likewise from the samples with a finite k_B. @p q_min is copied. std::invalid_argument
/// when no sample has k_F > 0.
ModelCorrection fit_correction(const std::vector<CorrectionSample>& samples, double q_min, double m_min = 0);

}  // namespace vca::design
