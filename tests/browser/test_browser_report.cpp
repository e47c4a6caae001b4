// report.html of a real `vca run` opened in headless Chromium (issue 16): every image decodes at
// the pixel size its width/height attributes promise, no console errors, every section present
// in order, and "print to PDF" gives a page count in a sane range. The run is
// tests/browser/report_small.toml (the paper's actuator, coarse and short: seconds, not the main
// job's 40 s), made once by the test BrowserRun.SmallCase (the ctest fixture browser_run; run
// the binary alone and it comes first). Without a browser every test is SKIPPED with the
// reason, never passed.
//
// How: chromium --headless --dump-dom prints the DOM after the load; a copy of the report with a
// checking script in <head> (the report itself has none) writes its findings into the DOM as
// JSON: per image complete and naturalWidth/Height, the section ids, and every console.error
// and uncaught error. Console messages of the unmodified report are read from Chromium's own log
// (--enable-logging=stderr), and a page that logs an error proves that this detector sees one.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace fs = std::filesystem;

namespace {

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

int shell(const std::string& cmd) {
  const int st = std::system(cmd.c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

/// The browser: $VCA_CHROMIUM, else the first of the usual names on PATH; "" if none.
std::string find_browser() {
  if (const char* e = std::getenv("VCA_CHROMIUM"); e && *e) return fs::exists(e) ? e : "";
  const char* path = std::getenv("PATH");
  std::stringstream ss(path ? path : "");
  std::string dir;
  while (std::getline(ss, dir, ':'))
    for (const char* n : {"chromium", "chromium-browser", "google-chrome"})
      if (fs::exists(fs::path(dir) / n)) return (fs::path(dir) / n).string();
  return "";
}

/// The run (the ctest fixture BrowserRun.SmallCase writes it) and the browser's scratch files.
const fs::path run_dir = VCA_BROWSER_RUN_DIR;
const fs::path work = fs::path(::testing::TempDir()) / "vca_browser_report";

/// Headless Chromium on @p page with extra @p args; stdout and stderr into work/<tag>.out and
/// .err. As root (CI containers) the sandbox cannot start: --no-sandbox. A fresh profile per
/// call (named by @p tag), so parallel ctest processes do not share one.
int chromium(const std::string& browser, const fs::path& page, const std::string& args, const std::string& tag) {
  const fs::path profile = work / fmt::format("profile_{}", tag);
  fs::remove_all(profile);
  return shell(fmt::format("timeout 120 '{}' --headless --no-sandbox --disable-gpu --no-first-run --disable-extensions "
                           "--disable-background-networking --user-data-dir='{}' {} 'file://{}' > '{}' 2> '{}'",
                           browser, profile.string(), args, fs::absolute(page).string(),
                           (work / (tag + ".out")).string(), (work / (tag + ".err")).string()));
}
std::string out_of(const std::string& tag) { return read(work / (tag + ".out")); }
std::string err_of(const std::string& tag) { return read(work / (tag + ".err")); }

/// Console messages of level error in Chromium's log: "CONSOLE" lines (headless prints them as
/// `INFO:CONSOLE(line)] "text", source: ...` or `:ERROR:CONSOLE`), and uncaught exceptions.
std::vector<std::string> console_errors(const std::string& log) {
  std::vector<std::string> bad;
  std::stringstream ss(log);
  std::string line;
  while (std::getline(ss, line))
    if (line.find("CONSOLE") != std::string::npos || line.find("Uncaught") != std::string::npos) bad.push_back(line);
  return bad;
}

constexpr const char* kNoBrowser =
    "no browser: chromium not found (VCA_CHROMIUM, or chromium on PATH); scripts/install-deps installs Debian's "
    "chromium. report.html was NOT checked in a browser.";

class BrowserReport : public ::testing::Test {
 protected:
  void SetUp() override {
    browser_ = find_browser();
    if (browser_.empty()) GTEST_SKIP() << kNoBrowser;
    fs::create_directories(work);
    ASSERT_TRUE(fs::exists(report())) << report() << " is missing: the fixture BrowserRun.SmallCase makes it";
  }
  static fs::path report() { return run_dir / "report.html"; }
  std::string browser_;
};

}  // namespace

// The fixture (ctest FIXTURES_SETUP browser_run): `vca run` of the small case, report.html last.
TEST(BrowserRun, SmallCase) {
  if (find_browser().empty()) GTEST_SKIP() << kNoBrowser;
  fs::remove_all(run_dir);
  fs::create_directories(run_dir.parent_path());
  const fs::path log = run_dir.string() + ".log";
  const int code = shell(fmt::format("'{}' -q run '{}/tests/browser/report_small.toml' -o '{}' > '{}' 2>&1", VCA_EXE,
                                     VCA_SOURCE_DIR, run_dir.string(), log.string()));
  ASSERT_EQ(code, 0) << read(log);
  ASSERT_TRUE(fs::exists(run_dir / "report.html")) << read(log);
}

namespace {

// Placed first in <head>: collects console.error and uncaught errors from the start; at the load
// event (every data: image fetched and decoded by then; a broken one has naturalWidth 0: HTML
// "img.complete" and the broken state) writes the findings as JSON into <pre id="vca-check">,
// synchronously, so that --dump-dom has them (a promise such as img.decode() may resolve after
// the dump).
constexpr const char* probe = R"(<script>
window.__errs = [];
const __ce = console.error.bind(console);
console.error = (...a) => { window.__errs.push(a.join(' ')); __ce(...a); };
window.addEventListener('error', e => {
  const t = e.target;
  if (t && t.dataset && t.dataset.src === 'vca-control-broken') return;
  window.__errs.push(t && t.tagName ? 'failed to load ' + (t.dataset.src || t.tagName) : String(e.message || e.type));
}, true);
window.addEventListener('load', () => {
  const imgs = [...document.images].map(i => ({src: i.dataset.src || '', decoded: i.complete && i.naturalWidth > 0,
      complete: i.complete, nw: i.naturalWidth, nh: i.naturalHeight,
      w: Number(i.getAttribute('width')), h: Number(i.getAttribute('height'))}));
  const secs = [...document.querySelectorAll('section')].map(s => ({id: s.id, h2: s.querySelector('h2') ? 1 : 0}));
  const pre = document.createElement('pre');
  pre.id = 'vca-check';
  pre.textContent = JSON.stringify({imgs, secs, errors: window.__errs});
  document.body.appendChild(pre);
});
</script>
)";

nlohmann::json probe_page(const std::string& browser, const fs::path& page, const std::string& tag) {
  std::string html = read(page);
  const auto head = html.find("<head>");
  if (head == std::string::npos) return nullptr;
  html.insert(head + 6, probe);
  // Control: a truncated PNG that must be reported as not decoded (the check is not vacuous).
  const auto body_end = html.rfind("</body>");
  if (body_end == std::string::npos) return nullptr;
  html.insert(body_end, "<img data-src=\"vca-control-broken\" width=\"7\" height=\"5\" alt=\"\" "
                        "src=\"data:image/png;base64,iVBORw0KGgoAAAANSUhEUgAAAAcAAAAF\">\n");
  const fs::path copy = work / fmt::format("{}.html", tag);
  std::ofstream(copy, std::ios::binary) << html;
  if (chromium(browser, copy, "--virtual-time-budget=10000 --dump-dom", tag) != 0) return nullptr;
  const std::string dom = out_of(tag);
  const std::string open = "<pre id=\"vca-check\">";
  const auto b = dom.find(open);
  if (b == std::string::npos) return nullptr;
  const auto e = dom.find("</pre>", b);
  if (e == std::string::npos) return nullptr;
  std::string text = dom.substr(b + open.size(), e - b - open.size());
  // --dump-dom serialises the text node escaped: &amp; &lt; &gt; back (&amp; last).
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"&lt;", "<"}, {"&gt;", ">"}, {"&amp;", "&"}})
    for (auto p = text.find(from); p != std::string::npos; p = text.find(from, p + to.size()))
      text.replace(p, from.size(), to);
  return nlohmann::json::parse(text, nullptr, false);
}

}  // namespace

TEST_F(BrowserReport, EveryImageDecodesAtItsSizeAndEverySectionIsThere) {
  const nlohmann::json j = probe_page(browser_, report(), "probe");
  ASSERT_TRUE(j.is_object()) << "the probe found nothing in the DOM: " << err_of("probe");
  // The run's images: render 3 + 2 at the worst position, sweep 5, simulate 4, pareto 2 (the
  // small case has a magnet, iron, [dynamics] and [design]), and the probe's control.
  EXPECT_GE(j["imgs"].size(), 15u);
  bool control_seen = false;
  for (const auto& im : j["imgs"]) {
    if (im["src"] == "vca-control-broken") {
      control_seen = true;
      EXPECT_FALSE(im["decoded"].get<bool>()) << "a truncated PNG counted as decoded: " << im;
      continue;
    }
    EXPECT_TRUE(im["decoded"].get<bool>()) << im;
    EXPECT_TRUE(im["complete"].get<bool>()) << im;
    EXPECT_GT(im["w"].get<int>(), 0) << im;
    EXPECT_EQ(im["nw"], im["w"]) << im;
    EXPECT_EQ(im["nh"], im["h"]) << im;
  }
  EXPECT_TRUE(control_seen) << "the probe did not see its control image";
  const std::vector<std::string> ids = {"case",   "verdicts", "pareto",   "geometry",      "fields",
                                        "sweep",  "magnet",   "dynamics", "discrepancies", "provenance"};
  ASSERT_EQ(j["secs"].size(), ids.size()) << j["secs"];
  for (std::size_t i = 0; i < ids.size(); ++i) {
    EXPECT_EQ(j["secs"][i]["id"], ids[i]);
    EXPECT_EQ(j["secs"][i]["h2"], 1) << ids[i];
  }
  EXPECT_TRUE(j["errors"].empty()) << j["errors"];
  // Intended sizes: the field image at the case's [render] size_px = [640, 400], the sweep charts
  // at postproc::SweepPlotOptions' 1000 x 600 (two panels 1600 x 600).
  std::map<std::string, std::pair<int, int>> want = {{"render/flux_density.png", {640, 400}},
                                                     {"sweep/force.png", {1000, 600}},
                                                     {"sweep/force_constant.png", {1000, 600}},
                                                     {"sweep/inductance.png", {1000, 600}},
                                                     {"sweep/iron_saturation.png", {1600, 600}},
                                                     {"sweep/magnet.png", {1600, 600}}};
  for (const auto& im : j["imgs"])
    if (const auto it = want.find(im["src"].get<std::string>()); it != want.end()) {
      EXPECT_EQ(im["nw"].get<int>(), it->second.first) << im["src"];
      EXPECT_EQ(im["nh"].get<int>(), it->second.second) << im["src"];
      want.erase(it);
    }
  for (const auto& [src, size] : want) ADD_FAILURE() << src << " is not in the report";
}

TEST_F(BrowserReport, NoConsoleErrorsAndTheDetectorSeesOne) {
  ASSERT_EQ(chromium(browser_, report(), "--enable-logging=stderr --v=0 --virtual-time-budget=5000 --dump-dom", "plain"),
            0)
      << err_of("plain");
  EXPECT_NE(out_of("plain").find("<section id=\"provenance\">"), std::string::npos);
  EXPECT_TRUE(console_errors(err_of("plain")).empty()) << err_of("plain");
  // Control: the same detector on a page that logs an error must see it.
  const fs::path bad = work / "bad.html";
  std::ofstream(bad) << "<!DOCTYPE html><html><body><script>console.error('vca-probe-error')</script></body></html>";
  ASSERT_EQ(chromium(browser_, bad, "--enable-logging=stderr --v=0 --virtual-time-budget=2000 --dump-dom", "bad"), 0);
  EXPECT_FALSE(console_errors(err_of("bad")).empty()) << "the console detector missed console.error: " << err_of("bad");
}

TEST_F(BrowserReport, PrintsToPdfWithASanePageCount) {
  const fs::path pdf = work / "report.pdf";
  fs::remove(pdf);
  ASSERT_EQ(chromium(browser_, report(), fmt::format("--no-pdf-header-footer --print-to-pdf='{}'", pdf.string()), "pdf"), 0)
      << err_of("pdf");
  const std::string bytes = read(pdf);
  ASSERT_EQ(bytes.rfind("%PDF-", 0), 0u) << "not a PDF";
  // Pages are the objects of /Type /Page (not /Pages). Ten sections, the eight after the
  // verdicts each from a new page in print: at least 9; the figures two per row: not more than
  // 40.
  std::size_t pages = 0;
  for (const std::string key : {"/Type /Page", "/Type/Page"})
    for (auto p = bytes.find(key); p != std::string::npos; p = bytes.find(key, p + 1))
      pages += p + key.size() < bytes.size() && bytes[p + key.size()] != 's' ? 1 : 0;
  EXPECT_GE(pages, 9u);
  EXPECT_LE(pages, 40u);
  RecordProperty("pdf_pages", static_cast<int>(pages));
  std::printf("report.pdf: %zu pages, %zu bytes\n", pages, bytes.size());
}
