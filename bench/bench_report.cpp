// report.html for a run directory (issue 16; docs/performance.md "Report"): builds the document
// `repeats` times from the same files (the OS cache warm after the first), alone and with the
// atomic write.
// Target: < 1 s for the main job's output (out/paper_cvca).
//   ./build/bench/bench_report [DIR] [repeats]        (default out/paper_cvca, 5)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <vector>

#include <vca/report/report.hpp>

#include "bench_args.hpp"

int main(int argc, char** argv) {
  const vca::bench::Args args(argc, argv, "bench_report [DIR] [repeats]");
  args.at_most(2);
  const std::string dir = args.has(1) ? args.str(1) : "out/paper_cvca";
  const long repeats = args.has(2) ? args.integer(2, 1) : 5;
  // Build alone (read JSON/CSV/PNG, base64, HTML) and build + atomic write (write_file_atomic: a
  // staging file renamed into place). Wall times, and the process's CPU time (std::clock) per
  // build + write, which other work on the machine does not inflate.
  std::vector<double> tb, tw;
  std::size_t bytes = 0, images = 0;
  const auto since = [](auto t0) { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  const std::clock_t c0 = std::clock();
  for (long i = 0; i < repeats; ++i) {
    auto t0 = std::chrono::steady_clock::now();
    const vca::report::ReportResult built = vca::report::build_report(dir);
    tb.push_back(since(t0));
    if (built.html.empty()) return 1;
    t0 = std::chrono::steady_clock::now();
    const auto r = vca::report::write_report(dir);
    tw.push_back(since(t0));
    bytes = r.html.size(), images = r.images.size();
  }
  const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC / static_cast<double>(repeats);
  std::sort(tb.begin(), tb.end());
  std::sort(tw.begin(), tw.end());
  std::printf("report %s/report.html: %zu images, %.2f MB; build %.1f ms min / %.1f ms median; build + atomic write "
              "%.1f ms min / %.1f ms median (over %ld); CPU %.1f ms per build + write\n",
              dir.c_str(), images, static_cast<double>(bytes) / 1e6, 1e3 * tb.front(), 1e3 * tb[tb.size() / 2],
              1e3 * tw.front(), 1e3 * tw[tw.size() / 2], repeats, 1e3 * cpu);
  return 0;
}
