// report.html from synthetic run directories (vca::report, issue 16): every section present in
// order, every PNG embedded with its pixel size, numbers printed from the JSON as written, a
// missing output a "not available" line, byte-identical output for a fixed date, bad input an
// InputError and nothing written. The real run is checked in a browser by test_browser_report.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <vca/common/error.hpp>
#include <vca/raster/png.hpp>
#include <vca/report/report.hpp>
#include <vca/report/sha256.hpp>

#include "html.hpp"

namespace fs = std::filesystem;
using namespace vca;

namespace {

fs::path fresh(const std::string& name) {
  const fs::path d = fs::path(::testing::TempDir()) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void put(const fs::path& f, const std::string& text) {
  fs::create_directories(f.parent_path());
  std::ofstream(f, std::ios::binary) << text;
}

void put_png(const fs::path& f, int w, int h) {
  fs::create_directories(f.parent_path());
  raster::write_png(raster::Image(w, h, {200, 10, 10}), f);
}

std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (auto p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

/// A `vca run` directory with the keys the report reads (values from the paper case's run).
fs::path synthetic_run(const std::string& name) {
  const fs::path d = fresh(name);
  const nlohmann::json cand = {{"label", "case"},
                               {"verdict", "FAIL"},
                               {"reasons", {"force_below_requirement"}},
                               {"details", {"F = 10.48 N < 15 N required on x = 0..65 mm"}},
                               {"geometry_mm", {{"r", 15.0}, {"g", 5.0}, {"r_m", 15.0}, {"l_m", 60.0}, {"l", 6.0}}},
                               {"I_A", 1.8},
                               {"F_min_N", 10.47649506283686},
                               {"sat_fraction_max", 0.138}};
  put(d / "run.json", nlohmann::json{{"case", "paper<cvca>"},
                                     {"case_file", "cases/none.toml"},
                                     {"provenance", {{"case_sha256", std::string(64, 'a')}, {"threads", 2}}},
                                     {"mesh", {{"wall_s", 0.25}}},
                                     {"sweep", {{"wall_s", 4.13}}},
                                     {"verify", {{"recommended", nullptr}, {"closest_to_passing", cand}}},
                                     {"wall_s", 27.86}}
                          .dump());
  put(d / "verify_case/verify.json",
      nlohmann::json{{"rows", "case"}, {"settings", {{"F_required_N", 15.0}}}, {"closest_to_passing", cand}}.dump());
  put(d / "sweep/sweep.json",
      nlohmann::json{{"case", "paper<cvca>"},
                     {"x_mm", {0.0, 32.5, 65.0}},
                     {"threads", 2},
                     {"summary", {{"demag_ok", true}, {"magnets_at_worst_position", {{{"region", "magnet"}, {"Bd_avg_min_T", 0.3806}}}}}}}
          .dump());
  put(d / "sweep/table.csv", "x_mm,I_A,F_lorentz_N,K_N_per_A\n0,1.8,11.19821927,6.2\n32.5,1.8,16.2,9\n65,1.8,10.47649506,5.8\n");
  put_png(d / "sweep/force.png", 300, 200);
  put_png(d / "render/flux_density.png", 160, 90);
  put(d / "render/render.json", R"({"x_mm": 0})");
  return d;
}

}  // namespace

TEST(Report, EverySectionInOrderAndImagesAtTheirSize) {
  const fs::path d = synthetic_run("report_synthetic");
  report::ReportOptions o;
  o.generated_utc = "2026-01-01T00:00:00Z";
  const report::ReportResult r = report::write_report(d, o);
  EXPECT_EQ(r.file, d / "report.html");
  ASSERT_TRUE(fs::exists(r.file));
  std::ifstream in(r.file, std::ios::binary);
  const std::string html((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(html, r.html);
  std::size_t last = 0;
  for (const auto& s : report::sections()) {
    const auto p = html.find(fmt::format("<section id=\"{}\">", s.id));
    ASSERT_NE(p, std::string::npos) << s.id;
    EXPECT_GT(p, last) << s.id << " out of order";
    last = p;
  }
  // Both PNGs embedded, sized in pixels; no file reference outside data URIs.
  EXPECT_EQ(r.images, (std::vector<std::string>{"render/flux_density.png", "sweep/force.png"}));
  EXPECT_NE(html.find("width=\"300\" height=\"200\" data-src=\"sweep/force.png\""), std::string::npos);
  EXPECT_NE(html.find("width=\"160\" height=\"90\" data-src=\"render/flux_density.png\""), std::string::npos);
  EXPECT_EQ(count(html, "<img "), 2u);
  EXPECT_EQ(count(html, "src=\"data:image/png;base64,"), 2u);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("http://"), std::string::npos);
  EXPECT_EQ(html.find("https://"), std::string::npos);
  // The embedded bytes are the file's.
  std::ifstream png(d / "sweep/force.png", std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(png)), {});
  EXPECT_NE(html.find(report::html::base64(bytes)), std::string::npos);
  // Numbers as the JSON/CSV has them, names escaped.
  EXPECT_NE(html.find("paper&lt;cvca&gt;"), std::string::npos);
  EXPECT_EQ(html.find("paper<cvca>"), std::string::npos);
  EXPECT_NE(html.find("10.48"), std::string::npos);           // F_min_N of the verdict
  EXPECT_NE(html.find("<td>11.2</td>"), std::string::npos);   // table.csv at x = 0 (4 digits, 11.20)
  EXPECT_NE(html.find(std::string(64, 'a')), std::string::npos);  // recorded case SHA-256
  EXPECT_NE(html.find("<strong>none</strong>"), std::string::npos);  // nothing recommended
  EXPECT_NE(html.find("<span class=\"fail\">FAIL</span>"), std::string::npos);
  // What the run did not write says so.
  EXPECT_NE(html.find("step response (no sim.json"), std::string::npos);
  EXPECT_NE(html.find("not available"), std::string::npos);
  // A fixed date: byte-identical the second time.
  EXPECT_EQ(report::build_report(d, o).html, html);
}

TEST(Report, ASweepDirectoryAlone) {
  const fs::path d = fresh("report_sweep_only");
  put(d / "sweep.json", R"({"case": "s", "x_mm": [0, 1]})");
  put(d / "table.csv", "x_mm,I_A,F_lorentz_N\n0,1,2\n1,1,3\n");
  put_png(d / "force.png", 100, 80);
  put(d / "broken.json", "{");
  const report::ReportResult r = report::build_report(d);
  EXPECT_EQ(r.images, (std::vector<std::string>{"force.png"}));
  EXPECT_NE(r.html.find("FEA verification (no verify.json"), std::string::npos);
  for (const auto& s : report::sections()) EXPECT_NE(r.html.find(fmt::format("id=\"{}\"", s.id)), std::string::npos);
}

TEST(Report, UnreadableJsonIsANoteNotAnError) {
  const fs::path d = fresh("report_broken_json");
  put(d / "sweep.json", "{ not json");
  put(d / "sim.json", R"({"rise_time_s": 0.18})");
  const report::ReportResult r = report::build_report(d);
  EXPECT_NE(r.html.find("sweep.json: not readable as JSON"), std::string::npos);
  EXPECT_NE(r.html.find("<td>0.18</td>"), std::string::npos);
}

TEST(Report, BadDirectoryIsInputErrorAndWritesNothing) {
  EXPECT_THROW(report::write_report("/nonexistent/run"), common::InputError);
  const fs::path d = fresh("report_empty");
  put(d / "notes.txt", "nothing of vca");
  EXPECT_THROW(report::write_report(d), common::InputError);
  EXPECT_FALSE(fs::exists(d / "report.html"));
}
