#pragma once
// Space mapping of the analytic circuit (docs/theory.md 5.9, (T5.41)-(T5.43)): the circuit (the
// coarse model) designs, the FEA (the fine model) measures, the circuit is corrected by the
// measured force factor k_F(l/g) and designs again, until the FEA force of the recommended
// design meets the requirement over the whole stroke:
//
//   iteration 0   the start design, verified by the fine model -> sample (q_0, k_F,0)
//   iteration k   fit (T5.42) to the samples so far; two designs, verified together:
//                 "redesign": NSGA-II on the corrected circuit asked for F_N (1 + force_margin),
//                 with the validity constraints (T5.43) and the optimiser's B_g kept (the
//                 correction depends on l, so the family of 5.5 is no longer degenerate); the
//                 knee, rounded (T5.33, J re-solved on the corrected circuit), stator by the
//                 flux rule (T5.30);
//                 "current": the start's geometry with J re-solved on the corrected circuit;
//                 both are samples of the next fit (the "current" one last: the fit passes
//                 through it).
//                 A design whose FEA force reverses (k_F <= 0) is left out of the fit and raises
//                 m_min to reversal_raise x its l_m/s (T5.43).
//                 Once the "current" design meets the force it is kept and not re-made; the
//                 redesign goes on.
//   accepted      min_x F_FEA >= F_N (1 - force_tolerance) and no other failure but saturation
//                 (power, demagnetisation, a failed position reject a design; the stator sizing
//                 that follows removes saturation).
//   stop          an accepted redesign, or max_iterations, or
//                 no feasible redesign after the current one passed. Converged when either route
//                 was accepted; of the accepted designs the smaller actuator (pi R_A^2 L_A) is
//                 chosen; the reason is reported.
#include <array>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <vca/design/model_correction.hpp>
#include <vca/design/settings.hpp>
#include <vca/design/verify.hpp>

namespace vca::design {

struct SpaceMappingOptions {
  std::size_t max_iterations = 10; ///< iterations (1..50), the start not counted
  double force_margin = 0.02;      ///< the corrected circuit is asked for F_N (1 + force_margin)
  double force_tolerance = 0;      ///< converged when min_x F_FEA >= F_N (1 - force_tolerance)
  double q_min = 0;                ///< validity l >= q_min g (T5.43); 0 = none
  double m_min = 0.5;              ///< validity l_m >= m_min s (T5.43); 0 = none
  /// A verified design whose force reverses (k_F <= 0) raises m_min to this multiple of its
  /// l_m/s (T5.43: the reversal is the reluctance force of a coil beside iron; the circuit is not
  /// valid there, and the fit leaves it out).
  double reversal_raise = 1.25;
};

/// The fine model: verdicts of candidates (the FEA screening, verify_candidates, or a stand-in
/// in tests). Must return one verdict per candidate.
using FineModel =
    std::function<std::vector<CandidateVerdict>(const DesignSettings&, const std::vector<VerifyCandidate>&)>;

struct SpaceMappingIteration {
  std::size_t iteration = 0;        ///< 0 = the start
  std::string route = "start";      ///< start | redesign (NSGA-II on the corrected circuit) | current (start geometry, J re-solved)
  ModelCorrection correction;       ///< the correction this design was made with (identity at 0)
  VerifyCandidate candidate;
  CandidateVerdict verdict;
  double q = 0;                     ///< l / g of the built design
  double k_F_predicted = 1;         ///< the correction's k_F(q)
  double k_F_measured = 0;          ///< F_min / F_circuit (NaN if the FEA failed)
  double k_B_measured = 0;          ///< B_g,FEA / B_g,circuit
  double F_circuit = 0;             ///< the uncorrected circuit's force of the built design [N]
  double V_iron = 0;                ///< [m^3]
  std::vector<std::array<double, 3>> front;  ///< (r, g, r_m) of the corrected front [m] (empty at 0)
  std::string note;                 ///< rounding notes
};

struct SpaceMappingResult {
  std::vector<SpaceMappingIteration> iterations;  ///< [0] = the start
  ModelCorrection correction;        ///< fitted to all samples (the last fit)
  bool converged = false;            ///< a design was accepted (either route)
  bool redesign_converged = false;   ///< a redesign was accepted (the corrected front's recommended design)
  std::string reason;                ///< why it stopped, in words
  std::string last_redesign_failure; ///< the last iteration whose corrected circuit had no feasible design
  std::size_t fea_evaluations = 0;   ///< fine-model calls, the start included
  /// The chosen iteration: of the accepted designs the smaller envelope pi R_A^2 L_A; else the
  /// largest F_min.
  std::size_t best = 0;
};

/// Samples of the iterations with a finite measured k_F.
std::vector<CorrectionSample> correction_samples(const std::vector<SpaceMappingIteration>& its);

/// Run the loop from @p start (its verdict @p start_verdict by the same fine model). InputError
/// for max_iterations outside 1..50 or a negative margin/tolerance/q_min.
SpaceMappingResult run_space_mapping(const DesignSettings& s, const VerifyCandidate& start,
                                     const CandidateVerdict& start_verdict, const SpaceMappingOptions& options,
                                     const FineModel& fine);

/// The fine model of `vca verify`: verify_candidates with @p o.
FineModel fea_fine_model(const VerifyOptions& o);

}  // namespace vca::design
