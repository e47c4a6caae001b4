#pragma once
// `vca refine` (issue 17), shared by the command and `vca run`'s opt-in refine stage: the start
// candidate from --candidate, run_refine (design/refine.hpp), and its outputs staged under a
// prefix: refine.json, cvca.toml, refine_history.png, refine_front.png.
#include <string>

#include <vca/casefile/case.hpp>
#include <vca/common/output_dir.hpp>
#include <vca/design/refine.hpp>

namespace vca::app {

/// The start candidate of @p spec: "case" (the case's own [cvca] design, the default), a
/// pareto.csv written by `vca optimize` (its selected row) or "FILE.csv:ROW" (row ROW, 0-based,
/// as `vca verify --rows`). InputError for anything else.
design::VerifyCandidate refine_start(const casefile::Case& c, const design::DesignSettings& s, const std::string& spec);

/// Run the refinement of @p c from @p spec and stage its outputs under @p prefix (the caller commits).
design::RefineResult run_refine_stage(const casefile::Case& c, const std::string& spec, common::OutputDir& out,
                                      const std::string& prefix);

}  // namespace vca::app
