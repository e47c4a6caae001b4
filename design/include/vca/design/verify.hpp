#pragma once
// FEA verification of design candidates (`vca verify`, docs/theory.md 5.8): each candidate's
// [cvca] geometry (candidate_geometry, T5.34) is swept over its stroke at its rated current on
// the band mesh (postproc::run_sweep) and judged against the requirement:
//
//   force_below_requirement  F_dir(x) < F_N somewhere on the stroke (F_dir = F along the
//                            direction the design pushes, the analytic model's sign)
//   force_reversal           F_dir(x) <= 0 somewhere: the coil is pushed backwards
//   saturated                the one saturation verdict (T3.16) at any screening position
//   demagnetised             the magnet's disc-averaged operating point passes its knee (T3.13)
//   power_above_limit        P = I^2 R of the built coil above P_max (R of the meshed coil)
//   solver_failed            a mesh or a position could not be solved (with the reason)
//
// A candidate PASSes when no reason applies. Results do not depend on the thread count: each
// candidate's sweep is deterministic (T3.15) and candidates are independent.
#include <cstddef>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <vca/design/candidate_geometry.hpp>
#include <vca/design/pareto_csv.hpp>
#include <vca/design/settings.hpp>
#include <vca/mesh/cvca.hpp>
#include <vca/mesh/model.hpp>
#include <vca/mesh/problem.hpp>
#include <vca/postproc/postproc_options.hpp>
#include <vca/postproc/sweep.hpp>
#include <vca/solver/solver_options.hpp>

namespace vca::design {

/// One design to verify.
struct VerifyCandidate {
  std::size_t index = 0;          ///< pareto.csv row (or 0 for the case's own design)
  std::string label;              ///< "row 17", "case"
  bool selected = false;          ///< the optimiser's selected design
  std::optional<ParetoCsvRow> pareto;  ///< its pareto.csv row, if it came from one
  CandidateGeometry geometry;     ///< the [cvca] to mesh, with warnings
  /// Materials of its own (a tolerance sample's scaled B_r or B-H curve): they replace the
  /// VerifyOptions::materials of the same name for this candidate.
  std::map<std::string, mesh::MaterialSpec> materials;
};

struct VerifyOptions {
  std::size_t positions = 14;      ///< screening positions over [0, s], both ends included
  /// Currents per turn [A]; empty = each candidate's rated current (J (g - c)(l + s) / N).
  std::vector<double> currents;
  unsigned threads = 0;            ///< candidates in parallel (0 = default_thread_count())
  bool progress = true;
  bool keep_sweeps = false;        ///< keep each candidate's SweepResult (table.csv with --keep)
  solver::SolverOptions solver;
  postproc::PostprocOptions post;
  /// What the candidates are meshed with: the case's materials (library + its own), its [mesh]
  /// controls and [boundary] as written (mesh::cvca_model completes them per candidate).
  std::map<std::string, mesh::MaterialSpec> materials;
  mesh::MeshControls mesh_controls;
  mesh::BoundarySpec boundary;
  std::string source;              ///< the case file (messages)
  double F_required = 15;          ///< [N] (paper g3)
  double P_max = 40;               ///< [W] (paper g6)
  /// Test hook: candidates (positions in the list) whose geometry is made unbuildable before
  /// meshing, to prove that one failed candidate does not stop the others.
  std::vector<std::size_t> break_candidates_for_testing;
};

/// The verdict of one candidate and the numbers behind it (SI inside; the CSV converts).
struct CandidateVerdict {
  bool pass = false;
  std::vector<std::string> reasons;   ///< codes in the order above (force_below_requirement, ...)
  std::vector<std::string> details;   ///< one sentence per reason, with numbers and x ranges
  std::string status = "ok";          ///< ok | positions_failed | failed (nothing solved)
  std::string failure;                ///< why, when status != ok
  double I = 0;                       ///< current per turn swept [A]
  double F_min = 0, F_max = 0, x_F_min = 0;   ///< F_dir over the stroke [N, m]
  double F_below_from = 0, F_below_to = 0;    ///< the x range with F_dir < F_N (if any) [m]
  double K_min = 0, K_max = 0, K_ripple_pct = 0;  ///< K_dir = F_dir / I [N/A]; ripple (max-min)/mean
  double F_reluctance_max = 0;        ///< max |F - I kB_exact| (the part not linear in I) [N]
  double sat_fraction_max = 0;        ///< worst region fraction above the knee (T3.16)
  std::string sat_region;
  double sat_x = 0;                   ///< [m]
  double B_avg_max_iron = 0;          ///< [T] disc-averaged maximum over the stroke
  double B_magnet_min = 0;            ///< [T] minimum disc-averaged B.d
  double demag_margin = 0;            ///< 1 - H.d / H_knee at the worst point (>0 passes the knee; NaN: no knee)
  double P_fea = 0;                   ///< I^2 R of the meshed coil [W]
  double F_analytic = 0;              ///< the analytic model's F along the same direction [N]
  double F_fea_over_analytic = 0;     ///< mean F_dir over the stroke / F_analytic
  double B_g_analytic = 0;            ///< [T]
  double B_g_fea = 0;                 ///< |B_r| of the zero-current field mid-pole, mid-gap [T]
  double L_min = 0, L_max = 0;        ///< L_inc [H]
  int newton_iterations = 0;          ///< summed over the positions
  double wall_s = 0;
  std::optional<postproc::SweepResult> sweep;  ///< with keep_sweeps
};

/// The candidates of a case: its own [cvca] design (no pareto file) or the selected rows of a
/// pareto.csv through the one mapping. @p rows_spec as select_rows() (all, selected, 3,17,42,
/// spread:K).
std::vector<VerifyCandidate> case_candidates(const DesignSettings& s, const mesh::CvcaParams& case_cvca);
std::vector<VerifyCandidate> pareto_candidates(const DesignSettings& s, const std::vector<ParetoCsvRow>& rows,
                                               const std::string& rows_spec);

/// Verify @p candidates (parallel over candidates on common::item_runner(): threads, or the ranks
/// of an MPI job; one slot each). Never throws for a candidate that fails: it is marked (status,
/// failure) and the others go on. @p on_done is called after each candidate (progress), from
/// worker threads. Under MPI only the root rank gets the verdicts; the other ranks get an empty
/// vector. InputError for keep_sweeps with more than one rank.
std::vector<CandidateVerdict> verify_candidates(const DesignSettings& s, const std::vector<VerifyCandidate>& candidates,
                                                const VerifyOptions& options,
                                                const std::function<void(std::size_t)>& on_done = {});

/// A verdict as bytes and back, bit for bit (common/bytes.hpp): how a verdict travels from the
/// rank that computed it (common::item_runner()). The kept sweep does not travel.
std::string verdict_bytes(const CandidateVerdict& v);
CandidateVerdict verdict_from_bytes(const std::string& bytes);

/// The recommended design among the passing ones: the knee of the passing set (the largest
/// normalised distance below the plane through the passing extremes of (r, g, r_m), T5.31) —
/// or, when nothing passes, nothing.
std::optional<std::size_t> recommend(const DesignSettings& s, const std::vector<VerifyCandidate>& candidates,
                                     const std::vector<CandidateVerdict>& verdicts);
/// The candidate closest to passing (fewest reasons, then largest F_min) when nothing passes.
std::optional<std::size_t> closest_to_passing(const std::vector<CandidateVerdict>& verdicts);

/// verification.csv: one row per candidate (design variables and objectives as in pareto.csv,
/// verdict, reasons, F_min_N, ... status, wall_s; docs/case-format.md "vca verify").
std::string verification_csv_text(const std::vector<VerifyCandidate>& candidates,
                                  const std::vector<CandidateVerdict>& verdicts);
/// One candidate as a JSON object (verdict, reasons with numbers, geometry, warnings).
std::string candidate_json_text(const VerifyCandidate& c, const CandidateVerdict& v);

struct VerifySummaryInput {
  std::string case_name, pareto_file, rows_spec;
  const VerifyOptions* options = nullptr;
  const std::vector<VerifyCandidate>* candidates = nullptr;
  const std::vector<CandidateVerdict>* verdicts = nullptr;
  std::optional<std::size_t> recommended, closest;
  unsigned threads = 1;
  double wall_s = 0;
};
/// verify.json: settings, counts (verified, pass, fail by reason, failed), the best passing
/// candidate (or the closest to passing), every candidate, wall time.
std::string verify_json_text(const VerifySummaryInput& in);
/// verified_front.png: the front (axes of pareto.png) with the verified candidates coloured by
/// verdict and first failure reason, the optimiser's selected design marked.
std::vector<unsigned char> verified_front_png(const std::vector<ParetoCsvRow>& front,
                                              const std::vector<VerifyCandidate>& candidates,
                                              const std::vector<CandidateVerdict>& verdicts);

}  // namespace vca::design
