#pragma once
// The FEA verification of design candidates (issue 12), shared by `vca verify` and `vca run`'s
// verify stage: candidates -> screening sweeps -> verdicts -> verification.csv, verify.json,
// verified_front.png, candidates/<index>/cvca.toml (and table.csv with keep).
#include <optional>
#include <string>
#include <vector>

#include <vca/casefile/case.hpp>
#include <vca/common/output_dir.hpp>
#include <vca/design/verify.hpp>

namespace vca::app {

struct VerifyRequest {
  std::string pareto;              ///< pareto.csv; empty = the case's own [cvca] design
  std::string rows = "all";        ///< --rows
  std::size_t positions = 14;
  std::vector<double> currents;    ///< [A]; empty = rated
  unsigned threads = 0;
  bool keep = false;               ///< candidates/<index>/table.csv too
};

struct VerifyRun {
  std::vector<design::VerifyCandidate> candidates;
  std::vector<design::CandidateVerdict> verdicts;
  std::optional<std::size_t> recommended, closest;
  std::size_t verified = 0, passed = 0;
  double wall_s = 0;
};

/// The verify options of a case (casefile::verify_options) with the request's positions,
/// currents, threads and keep; InputError for bad values.
design::VerifyOptions verify_options(const casefile::Case& c, const VerifyRequest& rq);

/// The verification without its outputs: candidates, verdicts, recommendation. Under MPI only
/// rank 0's result is complete (the other ranks only work: their verdicts are empty).
VerifyRun compute_verify_stage(const casefile::Case& c, const VerifyRequest& rq);
/// Stage the outputs of @p run under @p prefix (the caller commits).
void write_verify_stage(const casefile::Case& c, const VerifyRequest& rq, const VerifyRun& run,
                        common::OutputDir& out, const std::string& prefix);
/// Both: run the verification and stage its outputs under @p prefix (the caller commits).
VerifyRun run_verify_stage(const casefile::Case& c, const VerifyRequest& rq, common::OutputDir& out, const std::string& prefix);

}  // namespace vca::app
