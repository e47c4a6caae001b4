#pragma once
// `vca refine` (issue 17, docs/theory.md 5.9): FEA in the loop of the design.
//   1. the start candidate is screened by FEA (verify_candidates with the screening settings);
//   2. when it misses the force, space mapping (space_mapping.hpp, T5.41-T5.43) corrects the
//      circuit and re-designs until the FEA force meets the requirement (or says why not);
//   3. the stator of the design so found is sized by FEA (stator_sizing.hpp, T5.40): least iron
//      with the saturation verdict passing and the force kept;
//   4. the final design is verified with the normal `vca verify` settings.
// Outputs: refine.json, cvca.toml, refine_history.png, refine_front.png (app/src/cmd_refine.cpp).
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <vca/design/settings.hpp>
#include <vca/design/space_mapping.hpp>
#include <vca/design/stator_sizing.hpp>
#include <vca/design/verify.hpp>

namespace vca::design {

/// [refine] (docs/case-format.md). SI.
struct RefineOptions {
  bool space_mapping = true;          ///< step 2 when the start misses the force
  bool stator_sizing = true;          ///< step 3
  std::size_t screening_positions = 8;  ///< positions of the loop's FEA screening (2..200)
  SpaceMappingOptions mapping;
  StatorSizingOptions stator;         ///< its `screening` is filled in by run_refine
  bool stage_in_run = false;          ///< `vca run` runs a refine stage (opt-in: 15-30 s on the paper case)
};

struct RefineResult {
  VerifyCandidate start;
  CandidateVerdict start_verdict;          ///< screening settings
  std::optional<SpaceMappingResult> mapping;
  std::vector<std::array<double, 3>> front_uncorrected;  ///< (r, g, r_m) [m] of the uncorrected front (with mapping)
  std::optional<StatorSizingResult> stator;
  VerifyCandidate final_candidate;
  CandidateVerdict final_verdict;          ///< the normal verify settings
  double sat_threshold = 0.1;              ///< t of the saturation verdict (T3.16)
  std::size_t fea_evaluations = 0;         ///< screening sweeps and the final verification
  double wall_s = 0;
};

/// Run steps 1-4. @p screening: the loop's FEA (positions = o.screening_positions is set here);
/// @p final_verify: the normal verify settings. InputError for out-of-range options.
RefineResult run_refine(const DesignSettings& s, const VerifyCandidate& start, const RefineOptions& o,
                        VerifyOptions screening, const VerifyOptions& final_verify);

/// refine.json (docs/case-format.md "vca refine").
std::string refine_json_text(const RefineResult& r, const RefineOptions& o, const std::string& case_name,
                             const std::string& candidate_spec);
/// refine_history.png: FEA F_min and the circuit's prediction per space-mapping iteration; iron
/// volume and saturation fraction per stator-sizing evaluation.
std::vector<unsigned char> refine_history_png(const RefineResult& r, const DesignSettings& s, const RefineOptions& o);
/// refine_front.png: the uncorrected and the last corrected front (r over g) with the designs.
std::vector<unsigned char> refine_front_png(const RefineResult& r);

}  // namespace vca::design
