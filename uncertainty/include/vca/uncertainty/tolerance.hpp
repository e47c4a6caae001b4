#pragma once
// Tolerance analysis of one design (`vca tolerance`, docs/theory.md 7): Latin-hypercube samples
// of the [tolerance] deviations (T7.1), one built actuator per sample (T7.2), each verified by
// the screening sweep of `vca verify` (design::verify_candidates: T5.36, T5.37), then quantiles,
// yield and sensitivities (T7.3-T7.5) and the outputs tolerance.csv, tolerance.json,
// histograms.png, tornado.png.
//
// The study is planned here and analysed here; the sweeps run wherever the caller runs
// verify_candidates (threads, or MPI ranks): the verdicts depend on the candidates only, so
// the outputs do not depend on where or in which order the samples were verified.
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include <vca/design/settings.hpp>
#include <vca/design/verify.hpp>
#include <vca/mesh/cvca.hpp>
#include <vca/uncertainty/tolerance_spec.hpp>

namespace vca::uncertainty {

/// A planned study: candidates[0] is the nominal design, candidates[i] (i >= 1) sample i with
/// deviations[i - 1] (SI: fractions and m, in spec.tolerances order).
struct ToleranceStudy {
  ToleranceSpec spec;
  std::vector<double> u;                        ///< LHS probabilities, samples x tolerances, row-major
  std::vector<std::vector<double>> deviations;  ///< per sample
  std::vector<design::VerifyCandidate> candidates;
};

/// Plan the study: check_tolerances (InputError naming @p file), the LHS points, each sample's
/// built actuator (perturb, T7.2) as a verification candidate carrying the materials it
/// changes (the magnet's, the core's; the others come from the verify options).
ToleranceStudy plan_tolerance(const design::DesignSettings& s, const mesh::CvcaParams& nominal,
                              const std::map<std::string, mesh::MaterialSpec>& materials, const ToleranceSpec& spec,
                              const std::string& file);

/// CPU seconds one screening position costs per triangle of the band mesh, measured on the
/// paper case: 1.46 s per candidate of 14 positions on a 4 677-triangle band mesh
/// (docs/performance.md, bench_verify) -> 2.2e-5 s.
inline constexpr double cpu_s_per_triangle_position = 2.2e-5;
/// Most CPU time a study may need by its estimate: 1e7 s (2 800 CPU hours, 5.4 h on 512 ranks).
inline constexpr double max_cpu_s = 1e7;

/// The estimated CPU time of a study [s], made before it is planned: (samples + 1) x positions x
/// triangles of the nominal band mesh (mesh::estimate_mesh) x cpu_s_per_triangle_position.
double estimate_cpu_s(const mesh::CvcaParams& nominal, const ToleranceSpec& spec, const design::VerifyOptions& o);

/// One output of the screening verdict, in case units.
struct OutputColumn {
  const char* column;  ///< tolerance.csv / tolerance.json name (F_min_N, K_ripple_pct, ...)
  double (*value)(const design::CandidateVerdict&);
};
const std::vector<OutputColumn>& output_columns();

/// Quantile levels reported (T7.3).
inline constexpr double quantile_levels[] = {0, 0.05, 0.25, 0.5, 0.75, 0.95, 1};

/// Statistics of one output over the samples that were verified (status != failed) and where
/// it is finite.
struct OutputStats {
  std::string column;
  std::size_t n = 0;
  double mean = 0, std = 0, nominal = 0;
  std::vector<double> quantiles;  ///< at quantile_levels
  double r2 = 0;                  ///< of the linear regression (T7.5)
  std::vector<double> b;          ///< regression slope per unit deviation (SI), per tolerance
  std::vector<double> src;        ///< standardized regression coefficients, per tolerance
  std::vector<double> spearman;   ///< rank correlations, per tolerance
  /// Tornado bars (T7.5): b_j x (-t_j), b_j x (+t_j), the output's change [case units] with
  /// tolerance j at either end of its band and the others nominal.
  std::vector<double> low, high;
  /// Tolerances by |SRC|, largest first; empty when the regression needs more samples (fewer
  /// than tolerances + 2 verified: then b, src, low, high are NaN).
  std::vector<std::size_t> ranking;
};

struct ToleranceAnalysis {
  std::size_t samples = 0, verified = 0, pass = 0;
  double yield = 0;               ///< pass / samples (a failed sample does not pass)
  double yield_lo = 0, yield_hi = 1;  ///< Wilson 95 % interval (T7.4)
  std::map<std::string, std::size_t> fail_by_reason;
  std::vector<OutputStats> outputs;   ///< in output_columns() order
  const OutputStats& output(const std::string& column) const;
};

/// @p verdicts[i] belongs to study.candidates[i].
ToleranceAnalysis analyse(const ToleranceStudy& study, const std::vector<design::CandidateVerdict>& verdicts);

/// tolerance.csv: one row per sample (0 = nominal): sample, the deviations (d_<name>_pct,
/// d_<name>_mm), I_A, the outputs, verdict, reasons, status, reason, wall_s.
std::string tolerance_csv_text(const ToleranceStudy& study, const std::vector<design::CandidateVerdict>& verdicts);

struct ToleranceSummaryInput {
  std::string case_name;
  const ToleranceStudy* study = nullptr;
  const std::vector<design::CandidateVerdict>* verdicts = nullptr;
  const ToleranceAnalysis* analysis = nullptr;
  const design::VerifyOptions* options = nullptr;
  double estimated_cpu_s = 0;
  unsigned threads = 1;  ///< --threads or the default (as verify.json's settings.threads)
  double wall_s = 0;
};
/// tolerance.json: settings, tolerances, nominal verdict, counts, yield with its interval,
/// quantiles, sensitivity (measure named), most_influential, wall time.
std::string tolerance_json_text(const ToleranceSummaryInput& in);

/// histograms.png: F_min_N, K_ripple_pct, L_max_mH and sat_fraction_max over the samples, with
/// the nominal value and (F_min) the requirement marked.
std::vector<unsigned char> histograms_png(const ToleranceAnalysis& a, const ToleranceStudy& study,
                                          const std::vector<design::CandidateVerdict>& verdicts, double F_required);
/// tornado.png: F_min_N's bars b_j (-t_j, +t_j) per tolerance, ranked by |SRC|.
std::vector<unsigned char> tornado_png(const ToleranceAnalysis& a, const ToleranceStudy& study);

}  // namespace vca::uncertainty
