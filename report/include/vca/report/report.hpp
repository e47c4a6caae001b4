#pragma once
// report.html: one self-contained design-review document from a run directory (issue 16).
//
//   vca::report::ReportResult r = vca::report::write_report("out/paper_cvca");  // -> report.html
//
// It reads only files that vca wrote (JSON, CSV, PNG) and never recomputes a physical number:
// every figure in it is a value of run.json, sweep.json, table.csv, verify.json, sim.json,
// optimize.json, render.json or mesh.json, printed in the unit its key names. Each output is
// looked for in its stage folder of a `vca run` directory (sweep/, verify/, ...) and in the
// directory itself, so a `vca sweep`, `vca verify` or `vca simulate` directory works as well.
// A missing file or key makes its section say "not available"; it is never an error.
// Images are embedded as base64 data URIs (no network, no JavaScript); print CSS for PDF.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace vca::report {

struct ReportOptions {
  /// Date of the report (ISO 8601, UTC); empty = now. Tests fix it for byte-identical output.
  std::string generated_utc;
  /// The directory's name as the report shows it; empty = @p dir's own name (vca run builds the
  /// report in its staging directory and passes the final name).
  std::string dir_name;
};

/// The sections of every report, in order: the id of each <section> (the browser test checks
/// them) and its heading.
struct SectionInfo {
  std::string id, title;
};
const std::vector<SectionInfo>& sections();

struct ReportResult {
  std::filesystem::path file;        ///< DIR/report.html
  std::string html;                  ///< the document
  std::vector<std::string> images;   ///< embedded PNGs, relative to DIR, in document order
  std::vector<std::string> found;    ///< the outputs found (relative paths)
  double wall_s = 0;                 ///< time to build and write it [s]
};

/// Build the document from @p dir without writing it. Throws vca::common::InputError if @p dir
/// is not a directory or holds none of the outputs above.
ReportResult build_report(const std::filesystem::path& dir, const ReportOptions& options = {});
/// build_report, then write DIR/report.html atomically (common::write_file_atomic).
ReportResult write_report(const std::filesystem::path& dir, const ReportOptions& options = {});

/// The program's version ("0.1.0", CMake's project version) and the git commit it was built
/// from (12 hex digits, "+dirty" with uncommitted changes; "unknown" outside a git checkout).
std::string vca_version();
std::string git_hash();
/// The time now as ISO 8601 UTC ("2026-12-17T08:00:00Z").
std::string utc_now();

}  // namespace vca::report
