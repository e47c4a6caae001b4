// report.html: the sections of sections.cpp in one page, with a print style sheet (A4, figures
// kept whole, a page break before each section after the verdicts: page 1 is the case and its
// verdicts).
#include <vca/report/report.hpp>

#include <chrono>
#include <ctime>

#include <fmt/format.h>

#include <vca/common/output_dir.hpp>
#include <vca/report/sha256.hpp>

#include "document.hpp"
#include "html.hpp"
#include "sections.hpp"

namespace vca::report {

namespace {

}  // namespace

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

namespace {

/// "out/paper_cvca/" and "out/paper_cvca/." -> "paper_cvca".
std::string dir_name_of(const std::filesystem::path& dir) {
  std::filesystem::path p = std::filesystem::absolute(dir).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  return p.filename().string();
}

// Screen: a readable column; print: A4 portrait, 15 mm margins, no section split inside a
// figure or a table row, images scaled to the text width. No web fonts, no scripts.
constexpr const char* css = R"(
:root { color-scheme: light; }
body { font-family: "DejaVu Sans", Arial, sans-serif; font-size: 10.5pt; line-height: 1.35; color: #111;
       max-width: 1100px; margin: 1.5em auto; padding: 0 1em; }
h1 { font-size: 18pt; margin-bottom: 0.2em; }
h2 { font-size: 14pt; border-bottom: 2px solid #1f77b4; padding-bottom: 2px; margin-top: 1.6em; }
h3 { font-size: 11.5pt; margin-bottom: 0.3em; }
table { border-collapse: collapse; margin: 0.5em 0; font-size: 9.5pt; }
th, td { border: 1px solid #bbb; padding: 2px 6px; vertical-align: top; text-align: left; }
th { background: #eef3f8; }
table.num td { text-align: right; }
table.kv td:first-child { font-weight: bold; white-space: nowrap; }
table.verdicts ul { margin: 0; padding-left: 1.1em; }
.pass { color: #fff; background: #2ca02c; padding: 1px 6px; font-weight: bold; }
.fail { color: #fff; background: #d62728; padding: 1px 6px; font-weight: bold; }
.na { color: #777; font-style: italic; }
.small, .file { font-size: 8.5pt; color: #555; }
.figs { display: flex; flex-wrap: wrap; gap: 0.8em; }
figure { margin: 0.4em 0; flex: 1 1 46%; min-width: 300px; }
figure img { max-width: 100%; height: auto; border: 1px solid #ddd; }
figcaption { font-size: 9pt; }
code { font-size: 8.5pt; word-break: break-all; }
@page { size: A4; margin: 15mm; }
@media print {
  body { max-width: none; margin: 0; padding: 0; font-size: 9.5pt; }
  section { break-before: page; }
  section#case, section#verdicts { break-before: auto; }  /* page 1: the case and its verdicts */
  h2, h3 { break-after: avoid; }
  figure, tr, .verdicts { break-inside: avoid; }
  figure { flex: 1 1 46%; }
}
)";

}  // namespace

const std::vector<SectionInfo>& sections() {
  static const std::vector<SectionInfo> s = {
      {"case", "Case and requirements"},
      {"verdicts", "Verdicts"},
      {"pareto", "Pareto front and verification"},
      {"geometry", "Geometry"},
      {"fields", "Flux density and saturation"},
      {"sweep", "Sweep over the stroke"},
      {"magnet", "Magnet operating point"},
      {"dynamics", "Step response"},
      {"discrepancies", "The paper's discrepancies that affect the numbers"},
      {"provenance", "Provenance"}};
  return s;
}

ReportResult build_report(const std::filesystem::path& dir, const ReportOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  Document doc(dir);
  section::Context ctx{doc, options.generated_utc.empty() ? utc_now() : options.generated_utc,
                       options.dir_name.empty() ? dir_name_of(dir) : options.dir_name,
                       "", ""};
  // The case's fingerprint: as the run recorded it, else the case file hashed now (if found).
  if (const auto* h = html::at(doc.run, "/provenance/case_sha256"); h && h->is_string()) {
    ctx.case_sha256 = h->get<std::string>();
    ctx.case_sha256_source = "recorded by vca run";
  } else {
    const nlohmann::json* f = html::at(doc.run, "/case_file");
    if (!f) f = html::at(doc.sweep, "/case_file");
    if (f && f->is_string() && std::filesystem::is_regular_file(f->get<std::string>())) {
      ctx.case_sha256 = sha256_file(f->get<std::string>());
      ctx.case_sha256_source = "the case file as it is now, hashed by vca report";
    }
  }
  using Fn = std::string (*)(section::Context&);
  static const Fn fns[] = {section::case_requirements, section::verdicts, section::pareto,   section::geometry,
                           section::fields,            section::sweep,    section::magnet,   section::dynamics,
                           section::discrepancies,     section::provenance};
  const nlohmann::json* name = html::at(doc.run, "/case");
  if (!name) name = html::at(doc.sweep, "/case");
  if (!name) name = html::at(doc.verify, "/case");
  const std::string title = fmt::format("vca design review: {}", name ? html::num(name) : html::esc(ctx.dir_name));
  std::string body;
  for (std::size_t i = 0; i < sections().size(); ++i)
    body += fmt::format("<section id=\"{}\">\n<h2>{}. {}</h2>\n{}</section>\n", sections()[i].id, i + 1,
                        html::esc(sections()[i].title), fns[i](ctx));
  ReportResult r;
  r.html = fmt::format("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
                       "<meta name=\"generator\" content=\"vca {} ({})\">\n<title>{}</title>\n<style>{}</style>\n"
                       "</head>\n<body>\n<h1>{}</h1>\n<p class=\"small\">Generated {} by vca report {} from {}.</p>\n"
                       "{}</body>\n</html>\n",
                       vca_version(), git_hash(), title, css, title, html::esc(ctx.generated_utc), vca_version(),
                       html::esc(ctx.dir_name), body);
  r.file = dir / "report.html";
  r.images = doc.images();
  r.found = doc.found();
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

ReportResult write_report(const std::filesystem::path& dir, const ReportOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  ReportResult r = build_report(dir, options);
  common::write_file_atomic(r.file, [&](std::ostream& os) { os << r.html; });
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace vca::report
