#include "refine_stage.hpp"

#include <filesystem>

#include <fmt/format.h>

#include <vca/common/error.hpp>
#include <vca/common/progress.hpp>
#include <vca/design/candidate_geometry.hpp>
#include <vca/design/pareto_csv.hpp>

#include "verify_stage.hpp"

namespace vca::app {

design::VerifyCandidate refine_start(const casefile::Case& c, const design::DesignSettings& s, const std::string& spec) {
  if (spec == "case") {
    if (!c.model.cvca)
      throw common::InputError(c.file.string(), "cvca", 0,
                               "vca refine starts from the case's [cvca] design: the case has none (give --candidate "
                               "pareto.csv or pareto.csv:ROW from vca optimize)");
    auto cands = design::case_candidates(s, *c.model.cvca);
    return cands.front();
  }
  std::string file = spec, rows = "selected";
  const auto colon = spec.rfind(':');
  if (colon != std::string::npos && colon + 1 < spec.size() &&
      spec.find_first_not_of("0123456789", colon + 1) == std::string::npos) {
    file = spec.substr(0, colon);
    rows = spec.substr(colon + 1);
  }
  if (!std::filesystem::is_regular_file(file))
    throw common::InputError(file, "--candidate", 0,
                             "not a file: give case, a pareto.csv of vca optimize or pareto.csv:ROW");
  const auto front = design::read_pareto_csv(file);
  auto cands = design::pareto_candidates(s, front, rows);
  if (cands.empty()) throw common::InputError(file, "--candidate", 0, "no row selected (the file marks none)");
  return cands.front();
}

design::RefineResult run_refine_stage(const casefile::Case& c, const std::string& spec, common::OutputDir& out,
                                      const std::string& prefix) {
  const design::DesignSettings s = casefile::design_settings(c);
  const design::RefineOptions o = casefile::refine_options(c);
  const design::VerifyCandidate start = refine_start(c, s, spec);
  const design::VerifyOptions final_verify = verify_options(c, VerifyRequest{});
  design::VerifyOptions screening = final_verify;
  screening.progress = false;
  const design::RefineResult r = design::run_refine(s, start, o, screening, final_verify);

  out.write_text(prefix + "refine.json", design::refine_json_text(r, o, c.name(), spec));
  out.write_text(prefix + "cvca.toml",
                 fmt::format("# vca refine: {} refined from {} ({}, {} FEA evaluations)\n[case]\nname = \"{}_refined\"\n\n{}",
                             c.name(), spec == "case" ? c.file.string() : spec, r.final_verdict.pass ? "PASS" : "FAIL",
                             r.fea_evaluations, c.name(), design::cvca_toml_text(r.final_candidate.geometry.cvca)));
  auto png = [&](const std::string& name, const std::vector<unsigned char>& bytes) {
    out.write(prefix + name, [&](std::ostream& os) {
      os.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    });
  };
  png("refine_history.png", design::refine_history_png(r, s, o));
  png("refine_front.png", design::refine_front_png(r));
  return r;
}

}  // namespace vca::app
